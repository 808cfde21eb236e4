name: mm_table_0081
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
          dimensions: [1.45, 0.962, 0.04]
        - type: box
          dimensions: [0.05, 0.05, 0.731]
        - type: box
          dimensions: [0.05, 0.05, 0.731]
        - type: box
          dimensions: [0.05, 0.05, 0.731]
        - type: box
          dimensions: [0.05, 0.05, 0.731]
      primitive_poses:
        - position: {x: 0.125, y: -0.114, z: 0.751}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.55, y: -0.546, z: 0.365}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.8, y: -0.546, z: 0.365}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.55, y: 0.317, z: 0.365}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.8, y: 0.317, z: 0.365}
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
        - type: cylinder
          dimensions: [0.171, 0.045]
      primitive_poses:
        - position: {x: 0.518, y: -0.215, z: 0.857}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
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
          dimensions: [0.086, 0.033]
      primitive_poses:
        - position: {x: -0.105, y: -0.476, z: 0.814}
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
        - type: cylinder
          dimensions: [0.206, 0.041]
      primitive_poses:
        - position: {x: 0.143, y: -0.351, z: 0.874}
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
          dimensions: [0.076, 0.082, 0.164]
      primitive_poses:
        - position: {x: 0.075, y: -0.029, z: 0.853}
          orientation: {x: 0.0, y: 0.0, z: 0.4205033207703106, w: 0.9072909991954848}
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
          dimensions: [0.087, 0.076, 0.1]
      primitive_poses:
        - position: {x: -0.065, y: -0.039, z: 0.821}
          orientation: {x: 0.0, y: 0.0, z: -0.6495557555564224, w: 0.7603139617444397}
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
          dimensions: [0.081, 0.105, 0.189]
      primitive_poses:
        - position: {x: -0.435, y: 0.093, z: 0.865}
          orientation: {x: 0.0, y: 0.0, z: -0.5197001977394362, w: 0.8543487019183624}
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
        - type: cylinder
          dimensions: [0.107, 0.042]
      primitive_poses:
        - position: {x: -0.363, y: -0.222, z: 0.825}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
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
          dimensions: [0.135, 0.035]
      primitive_poses:
        - position: {x: 0.683, y: -0.262, z: 0.839}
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
        - type: box
          dimensions: [0.061, 0.12, 0.079]
      primitive_poses:
        - position: {x: 0.579, y: 0.284, z: 0.81}
          orientation: {x: 0.0, y: 0.0, z: -0.02449754905272688, w: 0.9996998900122023}
      meshes:
        []
      mesh_poses:
        []
    - id: clutter_9
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.084, 0.113, 0.148]
      primitive_poses:
        - position: {x: -0.156, y: -0.432, z: 0.845}
          orientation: {x: 0.0, y: 0.0, z: 0.402274612622703, w: 0.9155190527996969}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
