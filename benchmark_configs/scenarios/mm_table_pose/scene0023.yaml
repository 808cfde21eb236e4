name: mm_table_0023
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
          dimensions: [1.764, 0.918, 0.04]
        - type: box
          dimensions: [0.05, 0.05, 0.685]
        - type: box
          dimensions: [0.05, 0.05, 0.685]
        - type: box
          dimensions: [0.05, 0.05, 0.685]
        - type: box
          dimensions: [0.05, 0.05, 0.685]
      primitive_poses:
        - position: {x: 0.238, y: 0.027, z: 0.705}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.594, y: -0.382, z: 0.343}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 1.07, y: -0.382, z: 0.343}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.594, y: 0.436, z: 0.343}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 1.07, y: 0.436, z: 0.343}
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
          dimensions: [0.098, 0.083, 0.157]
      primitive_poses:
        - position: {x: 0.192, y: 0.113, z: 0.804}
          orientation: {x: 0.0, y: 0.0, z: 0.42684400360871283, w: 0.9043252714500934}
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
          dimensions: [0.212, 0.048]
      primitive_poses:
        - position: {x: -0.507, y: 0.247, z: 0.831}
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
          dimensions: [0.112, 0.062, 0.134]
      primitive_poses:
        - position: {x: 0.911, y: -0.054, z: 0.792}
          orientation: {x: 0.0, y: 0.0, z: -0.3824994972760097, w: 0.9239556994702721}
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
          dimensions: [0.217, 0.029]
      primitive_poses:
        - position: {x: 0.202, y: 0.328, z: 0.834}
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
          dimensions: [0.057, 0.059, 0.188]
      primitive_poses:
        - position: {x: 0.094, y: 0.248, z: 0.819}
          orientation: {x: 0.0, y: 0.0, z: 0.4114095370019368, w: 0.9114505981477284}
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
          dimensions: [0.074, 0.088, 0.054]
      primitive_poses:
        - position: {x: -0.412, y: 0.115, z: 0.752}
          orientation: {x: 0.0, y: 0.0, z: 0.6798074096365732, w: 0.7333906774722545}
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
          dimensions: [0.056, 0.085, 0.111]
      primitive_poses:
        - position: {x: -0.42, y: -0.294, z: 0.781}
          orientation: {x: 0.0, y: 0.0, z: 0.6790736791776563, w: 0.7340701180732816}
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
        - type: box
          dimensions: [0.079, 0.082, 0.064]
      primitive_poses:
        - position: {x: 0.513, y: -0.331, z: 0.757}
          orientation: {x: 0.0, y: 0.0, z: -0.14894372827546443, w: 0.9888456734027836}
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
          dimensions: [0.19, 0.037]
      primitive_poses:
        - position: {x: 0.427, y: 0.222, z: 0.82}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
