name: mm_table_0031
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
          dimensions: [1.464, 0.843, 0.04]
        - type: box
          dimensions: [0.05, 0.05, 0.734]
        - type: box
          dimensions: [0.05, 0.05, 0.734]
        - type: box
          dimensions: [0.05, 0.05, 0.734]
        - type: box
          dimensions: [0.05, 0.05, 0.734]
      primitive_poses:
        - position: {x: 0.284, y: -0.01, z: 0.754}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.398, y: -0.381, z: 0.367}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.966, y: -0.381, z: 0.367}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.398, y: 0.362, z: 0.367}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.966, y: 0.362, z: 0.367}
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
          dimensions: [0.075, 0.052, 0.08]
      primitive_poses:
        - position: {x: 0.29, y: 0.249, z: 0.815}
          orientation: {x: 0.0, y: 0.0, z: -0.6334471140979291, w: 0.7737859869763766}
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
          dimensions: [0.11, 0.047]
      primitive_poses:
        - position: {x: 0.749, y: 0.012, z: 0.829}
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
          dimensions: [0.157, 0.032]
      primitive_poses:
        - position: {x: -0.172, y: -0.057, z: 0.853}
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
          dimensions: [0.16, 0.025]
      primitive_poses:
        - position: {x: 0.007, y: -0.097, z: 0.854}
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
          dimensions: [0.051, 0.103, 0.139]
      primitive_poses:
        - position: {x: 0.014, y: -0.143, z: 0.844}
          orientation: {x: 0.0, y: 0.0, z: -0.5505308548716729, w: 0.8348148164918164}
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
          dimensions: [0.069, 0.067, 0.187]
      primitive_poses:
        - position: {x: 0.362, y: -0.302, z: 0.868}
          orientation: {x: 0.0, y: 0.0, z: 0.06545317481654923, w: 0.9978556418172091}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
