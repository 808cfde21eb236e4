name: mm_deep_shelf_0098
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
          dimensions: [0.69, 1.315, 0.03]
        - type: box
          dimensions: [0.69, 1.315, 0.03]
        - type: box
          dimensions: [0.69, 1.315, 0.03]
        - type: box
          dimensions: [0.69, 0.03, 1.256]
        - type: box
          dimensions: [0.69, 0.03, 1.256]
        - type: box
          dimensions: [0.03, 1.375, 1.256]
      primitive_poses:
        - position: {x: 2.71, y: 0.357, z: 0.436}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.71, y: 0.357, z: 0.839}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.71, y: 0.357, z: 1.241}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.71, y: -0.315, z: 0.628}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.71, y: 1.03, z: 0.628}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 3.07, y: 0.357, z: 0.628}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
