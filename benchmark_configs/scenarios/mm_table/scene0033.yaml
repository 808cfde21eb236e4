name: mm_table_0033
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
          dimensions: [1.319, 0.729, 0.04]
        - type: box
          dimensions: [0.05, 0.05, 0.735]
        - type: box
          dimensions: [0.05, 0.05, 0.735]
        - type: box
          dimensions: [0.05, 0.05, 0.735]
        - type: box
          dimensions: [0.05, 0.05, 0.735]
      primitive_poses:
        - position: {x: 0.245, y: 0.277, z: 0.755}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.365, y: -0.038, z: 0.368}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.854, y: -0.038, z: 0.368}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.365, y: 0.592, z: 0.368}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.854, y: 0.592, z: 0.368}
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
          dimensions: [0.135, 0.029]
      primitive_poses:
        - position: {x: 0.754, y: 0.341, z: 0.843}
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
          dimensions: [0.097, 0.092, 0.178]
      primitive_poses:
        - position: {x: 0.149, y: 0.196, z: 0.864}
          orientation: {x: 0.0, y: 0.0, z: -0.5887406705618541, w: 0.8083219796754127}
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
          dimensions: [0.076, 0.089, 0.081]
      primitive_poses:
        - position: {x: 0.697, y: 0.02, z: 0.816}
          orientation: {x: 0.0, y: 0.0, z: -0.15684964310757413, w: 0.9876224933936179}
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
          dimensions: [0.084, 0.059, 0.113]
      primitive_poses:
        - position: {x: -0.056, y: 0.057, z: 0.832}
          orientation: {x: 0.0, y: 0.0, z: 0.495143506881529, w: 0.8688112036530499}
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
          dimensions: [0.055, 0.096, 0.181]
      primitive_poses:
        - position: {x: 0.463, y: 0.057, z: 0.866}
          orientation: {x: 0.0, y: 0.0, z: -0.3625475783474792, w: 0.9319652640707048}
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
        - type: cylinder
          dimensions: [0.192, 0.046]
      primitive_poses:
        - position: {x: -0.038, y: 0.377, z: 0.871}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
