name: mm_deep_shelf_0077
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
          dimensions: [0.677, 1.484, 0.03]
        - type: box
          dimensions: [0.677, 1.484, 0.03]
        - type: box
          dimensions: [0.677, 1.484, 0.03]
        - type: box
          dimensions: [0.677, 1.484, 0.03]
        - type: box
          dimensions: [0.677, 0.03, 1.641]
        - type: box
          dimensions: [0.677, 0.03, 1.641]
        - type: box
          dimensions: [0.03, 1.544, 1.641]
        - type: box
          dimensions: [0.677, 0.03, 1.145]
      primitive_poses:
        - position: {x: 2.435, y: 0.915, z: 0.451}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.435, y: 0.915, z: 0.843}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.435, y: 0.915, z: 1.235}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.435, y: 0.915, z: 1.626}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.435, y: 0.158, z: 0.821}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.435, y: 1.672, z: 0.821}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.788, y: 0.915, z: 0.821}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.435, y: 0.915, z: 1.039}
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
          dimensions: [0.114, 0.154, 0.118]
      primitive_poses:
        - position: {x: 2.716, y: 1.277, z: 0.525}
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
          dimensions: [0.163, 0.199, 0.097]
      primitive_poses:
        - position: {x: 2.648, y: 0.414, z: 0.906}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: shelf_item_2
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.105, 0.161, 0.122]
      primitive_poses:
        - position: {x: 2.707, y: 0.534, z: 1.31}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
