name: mm_deep_shelf_0017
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
          dimensions: [0.742, 1.311, 0.03]
        - type: box
          dimensions: [0.742, 1.311, 0.03]
        - type: box
          dimensions: [0.742, 1.311, 0.03]
        - type: box
          dimensions: [0.742, 1.311, 0.03]
        - type: box
          dimensions: [0.742, 0.03, 1.646]
        - type: box
          dimensions: [0.742, 0.03, 1.646]
        - type: box
          dimensions: [0.03, 1.371, 1.646]
      primitive_poses:
        - position: {x: 2.698, y: -0.28, z: 0.348}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.698, y: -0.28, z: 0.776}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.698, y: -0.28, z: 1.203}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.698, y: -0.28, z: 1.631}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.698, y: -0.951, z: 0.823}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.698, y: 0.39, z: 0.823}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 3.084, y: -0.28, z: 0.823}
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
          dimensions: [0.198, 0.108, 0.109]
      primitive_poses:
        - position: {x: 2.946, y: 0.231, z: 0.845}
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
          dimensions: [0.112, 0.187, 0.232]
      primitive_poses:
        - position: {x: 2.974, y: 0.095, z: 1.334}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
