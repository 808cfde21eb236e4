name: mm_table_0064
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
          dimensions: [1.518, 0.847, 0.04]
        - type: box
          dimensions: [0.05, 0.05, 0.719]
        - type: box
          dimensions: [0.05, 0.05, 0.719]
        - type: box
          dimensions: [0.05, 0.05, 0.719]
        - type: box
          dimensions: [0.05, 0.05, 0.719]
      primitive_poses:
        - position: {x: -0.037, y: -0.171, z: 0.739}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.746, y: -0.545, z: 0.36}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.672, y: -0.545, z: 0.36}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.746, y: 0.202, z: 0.36}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.672, y: 0.202, z: 0.36}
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
          dimensions: [0.205, 0.041]
      primitive_poses:
        - position: {x: 0.156, y: -0.328, z: 0.862}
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
          dimensions: [0.231, 0.034]
      primitive_poses:
        - position: {x: -0.552, y: -0.196, z: 0.875}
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
          dimensions: [0.119, 0.058, 0.051]
      primitive_poses:
        - position: {x: -0.223, y: -0.311, z: 0.785}
          orientation: {x: 0.0, y: 0.0, z: 0.25030957884256927, w: 0.9681658508435709}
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
          dimensions: [0.21, 0.031]
      primitive_poses:
        - position: {x: -0.162, y: -0.16, z: 0.864}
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
          dimensions: [0.114, 0.056, 0.141]
      primitive_poses:
        - position: {x: 0.065, y: -0.345, z: 0.829}
          orientation: {x: 0.0, y: 0.0, z: -0.5299147181465836, w: 0.848050936849684}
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
          dimensions: [0.088, 0.111, 0.14]
      primitive_poses:
        - position: {x: -0.347, y: -0.231, z: 0.829}
          orientation: {x: 0.0, y: 0.0, z: -0.24595031283756816, w: 0.9692824374840918}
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
          dimensions: [0.204, 0.035]
      primitive_poses:
        - position: {x: -0.571, y: -0.11, z: 0.861}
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
          dimensions: [0.171, 0.045]
      primitive_poses:
        - position: {x: 0.203, y: -0.033, z: 0.845}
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
          dimensions: [0.063, 0.11, 0.078]
      primitive_poses:
        - position: {x: 0.159, y: 0.055, z: 0.798}
          orientation: {x: 0.0, y: 0.0, z: -0.6925369985634013, w: 0.7213823574366063}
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
          dimensions: [0.092, 0.067, 0.157]
      primitive_poses:
        - position: {x: -0.47, y: 0.049, z: 0.838}
          orientation: {x: 0.0, y: 0.0, z: 0.597997238388898, w: 0.8014981614946173}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
