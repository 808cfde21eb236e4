name: mm_deep_shelf_0062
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
          dimensions: [0.78, 1.561, 0.03]
        - type: box
          dimensions: [0.78, 1.561, 0.03]
        - type: box
          dimensions: [0.78, 1.561, 0.03]
        - type: box
          dimensions: [0.78, 1.561, 0.03]
        - type: box
          dimensions: [0.78, 0.03, 1.924]
        - type: box
          dimensions: [0.78, 0.03, 1.924]
        - type: box
          dimensions: [0.03, 1.621, 1.924]
      primitive_poses:
        - position: {x: 2.33, y: 0.722, z: 0.538}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.33, y: 0.722, z: 0.995}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.33, y: 0.722, z: 1.452}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.33, y: 0.722, z: 1.909}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.33, y: -0.074, z: 0.962}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.33, y: 1.517, z: 0.962}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.735, y: 0.722, z: 0.962}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: shelf_item_0
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.166, 0.182, 0.202]
      primitive_poses:
        - position: {x: 2.633, y: 1.097, z: 1.111}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
