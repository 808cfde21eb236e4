name: mm_deep_shelf_0041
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
          dimensions: [0.793, 1.629, 0.03]
        - type: box
          dimensions: [0.793, 1.629, 0.03]
        - type: box
          dimensions: [0.793, 1.629, 0.03]
        - type: box
          dimensions: [0.793, 0.03, 1.311]
        - type: box
          dimensions: [0.793, 0.03, 1.311]
        - type: box
          dimensions: [0.03, 1.689, 1.311]
      primitive_poses:
        - position: {x: 2.527, y: -0.268, z: 0.426}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.527, y: -0.268, z: 0.861}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.527, y: -0.268, z: 1.296}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.527, y: -1.097, z: 0.656}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.527, y: 0.561, z: 0.656}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.939, y: -0.268, z: 0.656}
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
          dimensions: [0.163, 0.18, 0.192]
      primitive_poses:
        - position: {x: 2.813, y: 0.103, z: 0.537}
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
          dimensions: [0.148, 0.191, 0.094]
      primitive_poses:
        - position: {x: 2.811, y: 0.365, z: 0.923}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
