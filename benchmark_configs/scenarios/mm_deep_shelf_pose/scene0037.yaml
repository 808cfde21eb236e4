name: mm_deep_shelf_0037
fixed_frame_transforms:
  []
robot_state:
  joint_state:
    name: []
    position: []
world:
  collision_objects:
    - id: shelf
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.665, 1.246, 0.03]
        - type: box
          dimensions: [0.665, 1.246, 0.03]
        - type: box
          dimensions: [0.665, 1.246, 0.03]
        - type: box
          dimensions: [0.665, 0.03, 1.257]
        - type: box
          dimensions: [0.665, 0.03, 1.257]
        - type: box
          dimensions: [0.03, 1.306, 1.257]
      primitive_poses:
        - position: {x: 2.569, y: -0.018, z: 0.405}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.569, y: -0.018, z: 0.824}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.569, y: -0.018, z: 1.242}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.569, y: -0.656, z: 0.628}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.569, y: 0.62, z: 0.628}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.917, y: -0.018, z: 0.628}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
