name: mm_table_0078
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
          dimensions: [1.656, 0.996, 0.04]
        - type: box
          dimensions: [0.05, 0.05, 0.719]
        - type: box
          dimensions: [0.05, 0.05, 0.719]
        - type: box
          dimensions: [0.05, 0.05, 0.719]
        - type: box
          dimensions: [0.05, 0.05, 0.719]
      primitive_poses:
        - position: {x: -0.184, y: 0.128, z: 0.739}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.962, y: -0.32, z: 0.36}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.594, y: -0.32, z: 0.36}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.962, y: 0.576, z: 0.36}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.594, y: 0.576, z: 0.36}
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
          dimensions: [0.054, 0.05, 0.083]
      primitive_poses:
        - position: {x: 0.23, y: 0.449, z: 0.801}
          orientation: {x: 0.0, y: 0.0, z: 0.43766491402284263, w: 0.8991381556987657}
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
          dimensions: [0.075, 0.109, 0.122]
      primitive_poses:
        - position: {x: -0.607, y: 0.511, z: 0.82}
          orientation: {x: 0.0, y: 0.0, z: -0.5239654272111811, w: 0.8517395324202138}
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
          dimensions: [0.053, 0.075, 0.064]
      primitive_poses:
        - position: {x: -0.623, y: -0.003, z: 0.791}
          orientation: {x: 0.0, y: 0.0, z: 0.3508699922575768, w: 0.936424181945964}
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
          dimensions: [0.183, 0.046]
      primitive_poses:
        - position: {x: 0.393, y: -0.116, z: 0.851}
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
          dimensions: [0.155, 0.047]
      primitive_poses:
        - position: {x: -0.871, y: -0.167, z: 0.837}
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
          dimensions: [0.091, 0.072, 0.063]
      primitive_poses:
        - position: {x: -0.533, y: 0.398, z: 0.791}
          orientation: {x: 0.0, y: 0.0, z: 0.26432117842243014, w: 0.9644347124805172}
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
          dimensions: [0.211, 0.026]
      primitive_poses:
        - position: {x: -0.806, y: 0.174, z: 0.865}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
