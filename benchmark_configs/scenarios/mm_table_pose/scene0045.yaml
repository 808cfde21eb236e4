name: mm_table_0045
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
          dimensions: [1.782, 0.893, 0.04]
        - type: box
          dimensions: [0.05, 0.05, 0.675]
        - type: box
          dimensions: [0.05, 0.05, 0.675]
        - type: box
          dimensions: [0.05, 0.05, 0.675]
        - type: box
          dimensions: [0.05, 0.05, 0.675]
      primitive_poses:
        - position: {x: 0.209, y: 0.223, z: 0.695}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.632, y: -0.173, z: 0.338}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 1.05, y: -0.173, z: 0.338}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.632, y: 0.619, z: 0.338}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 1.05, y: 0.619, z: 0.338}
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
          dimensions: [0.081, 0.087, 0.157]
      primitive_poses:
        - position: {x: 0.554, y: 0.448, z: 0.794}
          orientation: {x: 0.0, y: 0.0, z: 0.5020780778647187, w: 0.8648222960398683}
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
        - type: box
          dimensions: [0.087, 0.064, 0.163]
      primitive_poses:
        - position: {x: 0.459, y: 0.032, z: 0.797}
          orientation: {x: 0.0, y: 0.0, z: 0.19621854606137865, w: 0.9805601879444008}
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
        - type: cylinder
          dimensions: [0.24, 0.042]
      primitive_poses:
        - position: {x: -0.25, y: 0.108, z: 0.835}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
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
        - type: box
          dimensions: [0.109, 0.055, 0.199]
      primitive_poses:
        - position: {x: 0.198, y: -0.042, z: 0.815}
          orientation: {x: 0.0, y: 0.0, z: 0.6683586490759965, w: 0.7438391736157144}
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
        - type: cylinder
          dimensions: [0.168, 0.045]
      primitive_poses:
        - position: {x: 0.029, y: -0.113, z: 0.799}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: clutter_5
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.085, 0.066, 0.154]
      primitive_poses:
        - position: {x: 0.896, y: 0.017, z: 0.792}
          orientation: {x: 0.0, y: 0.0, z: -0.33207258549991303, w: 0.9432538353801712}
      meshes:
        []
      mesh_poses:
        []
    - id: clutter_6
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.115, 0.058, 0.114]
      primitive_poses:
        - position: {x: 0.6, y: 0.496, z: 0.772}
          orientation: {x: 0.0, y: 0.0, z: -0.25949572094454537, w: 0.9657442574571544}
      meshes:
        []
      mesh_poses:
        []
    - id: clutter_7
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: cylinder
          dimensions: [0.229, 0.025]
      primitive_poses:
        - position: {x: 0.134, y: 0.077, z: 0.83}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: clutter_8
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: cylinder
          dimensions: [0.244, 0.028]
      primitive_poses:
        - position: {x: 0.387, y: -0.036, z: 0.837}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
