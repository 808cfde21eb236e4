name: mm_table_0073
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
          dimensions: [1.323, 0.929, 0.04]
        - type: box
          dimensions: [0.05, 0.05, 0.683]
        - type: box
          dimensions: [0.05, 0.05, 0.683]
        - type: box
          dimensions: [0.05, 0.05, 0.683]
        - type: box
          dimensions: [0.05, 0.05, 0.683]
      primitive_poses:
        - position: {x: 0.041, y: -0.265, z: 0.703}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.571, y: -0.68, z: 0.342}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.653, y: -0.68, z: 0.342}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.571, y: 0.149, z: 0.342}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.653, y: 0.149, z: 0.342}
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
          dimensions: [0.21, 0.031]
      primitive_poses:
        - position: {x: -0.416, y: -0.243, z: 0.828}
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
        - type: box
          dimensions: [0.103, 0.07, 0.116]
      primitive_poses:
        - position: {x: 0.049, y: -0.409, z: 0.781}
          orientation: {x: 0.0, y: 0.0, z: 0.28019764922386625, w: 0.9599423302310505}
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
          dimensions: [0.075, 0.077, 0.191]
      primitive_poses:
        - position: {x: 0.382, y: -0.583, z: 0.819}
          orientation: {x: 0.0, y: 0.0, z: -0.2945647225713457, w: 0.9556315316148093}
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
          dimensions: [0.092, 0.029]
      primitive_poses:
        - position: {x: 0.129, y: -0.143, z: 0.769}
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
          dimensions: [0.084, 0.12, 0.14]
      primitive_poses:
        - position: {x: -0.362, y: -0.235, z: 0.793}
          orientation: {x: 0.0, y: 0.0, z: -0.6772363836899711, w: 0.7357655065348812}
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
          dimensions: [0.075, 0.056, 0.157]
      primitive_poses:
        - position: {x: 0.108, y: -0.554, z: 0.801}
          orientation: {x: 0.0, y: 0.0, z: 0.04997916927067833, w: 0.9987502603949663}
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
          dimensions: [0.082, 0.048]
      primitive_poses:
        - position: {x: -0.219, y: 0.042, z: 0.764}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
