name: mm_deep_shelf_0074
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
          dimensions: [0.771, 1.274, 0.03]
        - type: box
          dimensions: [0.771, 1.274, 0.03]
        - type: box
          dimensions: [0.771, 1.274, 0.03]
        - type: box
          dimensions: [0.771, 1.274, 0.03]
        - type: box
          dimensions: [0.771, 0.03, 1.841]
        - type: box
          dimensions: [0.771, 0.03, 1.841]
        - type: box
          dimensions: [0.03, 1.334, 1.841]
        - type: box
          dimensions: [0.771, 0.03, 1.227]
      primitive_poses:
        - position: {x: 2.028, y: 0.407, z: 0.569}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.028, y: 0.407, z: 0.988}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.028, y: 0.407, z: 1.407}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.028, y: 0.407, z: 1.826}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.028, y: -0.245, z: 0.92}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.028, y: 1.059, z: 0.92}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.428, y: 0.407, z: 0.92}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.028, y: 0.407, z: 1.197}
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
          dimensions: [0.138, 0.12, 0.168]
      primitive_poses:
        - position: {x: 2.339, y: 0.738, z: 1.087}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: shelf_item_1
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.107, 0.082, 0.14]
      primitive_poses:
        - position: {x: 2.336, y: 0.546, z: 1.492}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
