name: mm_passage_0044
fixed_frame_transforms:
  []
robot_state:
  joint_state:
    name: []
    position: []
world:
  collision_objects:
    - id: wall
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.365, 5.284, 2.0]
        - type: box
          dimensions: [0.365, 4.775, 2.0]
      primitive_poses:
        - position: {x: 0.14, y: -2.958, z: 1.0}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.14, y: 3.212, z: 1.0}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: beam
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.365, 1.141, 0.65]
      primitive_poses:
        - position: {x: 0.14, y: 0.254, z: 1.675}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: table
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.6, 0.8, 0.04]
        - type: box
          dimensions: [0.05, 0.05, 0.698]
        - type: box
          dimensions: [0.05, 0.05, 0.698]
        - type: box
          dimensions: [0.05, 0.05, 0.698]
        - type: box
          dimensions: [0.05, 0.05, 0.698]
      primitive_poses:
        - position: {x: 2.11, y: -0.051, z: 0.718}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 1.86, y: -0.401, z: 0.349}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.36, y: -0.401, z: 0.349}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 1.86, y: 0.299, z: 0.349}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.36, y: 0.299, z: 0.349}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: table_item_0
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: cylinder
          dimensions: [0.184, 0.044]
      primitive_poses:
        - position: {x: 2.059, y: 0.134, z: 0.83}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: table_item_1
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: cylinder
          dimensions: [0.127, 0.034]
      primitive_poses:
        - position: {x: 2.198, y: 0.176, z: 0.802}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
