name: mm_deep_shelf_0023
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
          dimensions: [0.742, 1.508, 0.03]
        - type: box
          dimensions: [0.742, 1.508, 0.03]
        - type: box
          dimensions: [0.742, 1.508, 0.03]
        - type: box
          dimensions: [0.742, 1.508, 0.03]
        - type: box
          dimensions: [0.742, 0.03, 1.85]
        - type: box
          dimensions: [0.742, 0.03, 1.85]
        - type: box
          dimensions: [0.03, 1.568, 1.85]
      primitive_poses:
        - position: {x: 2.007, y: -0.532, z: 0.536}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.007, y: -0.532, z: 0.969}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.007, y: -0.532, z: 1.402}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.007, y: -0.532, z: 1.835}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.007, y: -1.3, z: 0.925}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.007, y: 0.237, z: 0.925}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.393, y: -0.532, z: 0.925}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
