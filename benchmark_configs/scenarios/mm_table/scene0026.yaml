name: mm_table_0026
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
          dimensions: [1.439, 0.852, 0.04]
        - type: box
          dimensions: [0.05, 0.05, 0.711]
        - type: box
          dimensions: [0.05, 0.05, 0.711]
        - type: box
          dimensions: [0.05, 0.05, 0.711]
        - type: box
          dimensions: [0.05, 0.05, 0.711]
      primitive_poses:
        - position: {x: 0.043, y: 0.097, z: 0.731}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.627, y: -0.279, z: 0.355}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.712, y: -0.279, z: 0.355}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.627, y: 0.473, z: 0.355}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.712, y: 0.473, z: 0.355}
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
          dimensions: [0.087, 0.085, 0.133]
      primitive_poses:
        - position: {x: 0.128, y: -0.209, z: 0.817}
          orientation: {x: 0.0, y: 0.0, z: -0.5218344432070944, w: 0.8530467829390963}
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
          dimensions: [0.103, 0.057, 0.074]
      primitive_poses:
        - position: {x: -0.268, y: 0.392, z: 0.787}
          orientation: {x: 0.0, y: 0.0, z: 0.22846432821521653, w: 0.9735522845400599}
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
          dimensions: [0.067, 0.084, 0.102]
      primitive_poses:
        - position: {x: 0.602, y: -0.121, z: 0.802}
          orientation: {x: 0.0, y: 0.0, z: -0.3083899286505899, w: 0.9512600338008972}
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
          dimensions: [0.164, 0.042]
      primitive_poses:
        - position: {x: -0.477, y: 0.01, z: 0.833}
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
          dimensions: [0.068, 0.045]
      primitive_poses:
        - position: {x: 0.286, y: -0.123, z: 0.785}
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
          dimensions: [0.081, 0.061, 0.101]
      primitive_poses:
        - position: {x: 0.668, y: 0.159, z: 0.801}
          orientation: {x: 0.0, y: 0.0, z: -0.39631528266221494, w: 0.9181144790974428}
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
          dimensions: [0.107, 0.111, 0.164]
      primitive_poses:
        - position: {x: -0.126, y: 0.322, z: 0.833}
          orientation: {x: 0.0, y: 0.0, z: 0.5188455893298322, w: 0.8548679748551697}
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
          dimensions: [0.149, 0.032]
      primitive_poses:
        - position: {x: -0.25, y: 0.122, z: 0.826}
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
          dimensions: [0.108, 0.08, 0.103]
      primitive_poses:
        - position: {x: -0.042, y: 0.379, z: 0.802}
          orientation: {x: 0.0, y: 0.0, z: -0.6487951169435462, w: 0.7609631372347876}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
