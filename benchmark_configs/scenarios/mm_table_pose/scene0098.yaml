name: mm_table_0098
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
          dimensions: [1.776, 0.98, 0.04]
        - type: box
          dimensions: [0.05, 0.05, 0.721]
        - type: box
          dimensions: [0.05, 0.05, 0.721]
        - type: box
          dimensions: [0.05, 0.05, 0.721]
        - type: box
          dimensions: [0.05, 0.05, 0.721]
      primitive_poses:
        - position: {x: 0.146, y: 0.114, z: 0.741}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.692, y: -0.327, z: 0.36}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.985, y: -0.327, z: 0.36}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.692, y: 0.554, z: 0.36}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.985, y: 0.554, z: 0.36}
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
          dimensions: [0.104, 0.093, 0.116]
      primitive_poses:
        - position: {x: -0.09, y: 0.128, z: 0.819}
          orientation: {x: 0.0, y: 0.0, z: 0.1893498734662394, w: 0.9819096829231898}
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
          dimensions: [0.105, 0.059, 0.083]
      primitive_poses:
        - position: {x: 0.013, y: 0.424, z: 0.802}
          orientation: {x: 0.0, y: 0.0, z: -0.6011984385140411, w: 0.7990997669429512}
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
          dimensions: [0.132, 0.036]
      primitive_poses:
        - position: {x: 0.936, y: -0.197, z: 0.827}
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
        - type: cylinder
          dimensions: [0.188, 0.046]
      primitive_poses:
        - position: {x: 0.095, y: 0.087, z: 0.855}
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
        - type: cylinder
          dimensions: [0.224, 0.046]
      primitive_poses:
        - position: {x: -0.409, y: -0.209, z: 0.873}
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
          dimensions: [0.108, 0.068, 0.163]
      primitive_poses:
        - position: {x: 0.832, y: 0.1, z: 0.842}
          orientation: {x: 0.0, y: 0.0, z: 0.6728096269199367, w: 0.7398156567171686}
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
          dimensions: [0.083, 0.075, 0.132]
      primitive_poses:
        - position: {x: 0.327, y: -0.064, z: 0.827}
          orientation: {x: 0.0, y: 0.0, z: -0.17804564038223072, w: 0.9840222304099036}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
