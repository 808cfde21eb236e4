name: mm_table_0042
fixed_frame_transforms:
  []
robot_state:
  joint_state:
    name: []
    position: []
world:
  collision_objects:
    - id: table
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [1.311, 0.751, 0.04]
        - type: box
          dimensions: [0.05, 0.05, 0.715]
        - type: box
          dimensions: [0.05, 0.05, 0.715]
        - type: box
          dimensions: [0.05, 0.05, 0.715]
        - type: box
          dimensions: [0.05, 0.05, 0.715]
      primitive_poses:
        - position: {x: -0.278, y: -0.101, z: 0.735}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.884, y: -0.427, z: 0.357}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.327, y: -0.427, z: 0.357}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.884, y: 0.224, z: 0.357}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.327, y: 0.224, z: 0.357}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: clutter_0
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.086, 0.06, 0.128]
      primitive_poses:
        - position: {x: -0.258, y: -0.07, z: 0.819}
          orientation: {x: 0.0, y: 0.0, z: -0.25224540863437805, w: 0.9676632956885756}
      meshes:
        []
      mesh_poses:
        []
    - id: clutter_1
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: cylinder
          dimensions: [0.213, 0.044]
      primitive_poses:
        - position: {x: -0.333, y: -0.173, z: 0.862}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: clutter_2
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.106, 0.058, 0.156]
      primitive_poses:
        - position: {x: -0.228, y: -0.109, z: 0.833}
          orientation: {x: 0.0, y: 0.0, z: 0.17509277691431824, w: 0.9845519384331295}
      meshes:
        []
      mesh_poses:
        []
    - id: clutter_3
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.032]
      primitive_poses:
        - position: {x: -0.208, y: -0.096, z: 0.815}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: clutter_4
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.108, 0.072, 0.126]
      primitive_poses:
        - position: {x: -0.7, y: 0.123, z: 0.818}
          orientation: {x: 0.0, y: 0.0, z: -0.2931309444262154, w: 0.9560723034477021}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
