name: mm_table_0011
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
          dimensions: [1.283, 0.886, 0.04]
        - type: box
          dimensions: [0.05, 0.05, 0.696]
        - type: box
          dimensions: [0.05, 0.05, 0.696]
        - type: box
          dimensions: [0.05, 0.05, 0.696]
        - type: box
          dimensions: [0.05, 0.05, 0.696]
      primitive_poses:
        - position: {x: -0.101, y: 0.21, z: 0.716}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.692, y: -0.183, z: 0.348}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.49, y: -0.183, z: 0.348}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.692, y: 0.603, z: 0.348}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.49, y: 0.603, z: 0.348}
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
          dimensions: [0.111, 0.099, 0.061]
      primitive_poses:
        - position: {x: -0.224, y: 0.48, z: 0.766}
          orientation: {x: 0.0, y: 0.0, z: -0.37880062434174994, w: 0.9254783017436445}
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
          dimensions: [0.069, 0.033]
      primitive_poses:
        - position: {x: -0.125, y: -0.12, z: 0.771}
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
          dimensions: [0.163, 0.035]
      primitive_poses:
        - position: {x: -0.305, y: 0.377, z: 0.818}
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
          dimensions: [0.166, 0.048]
      primitive_poses:
        - position: {x: 0.074, y: 0.237, z: 0.819}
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
          dimensions: [0.12, 0.083, 0.148]
      primitive_poses:
        - position: {x: 0.084, y: -0.065, z: 0.81}
          orientation: {x: 0.0, y: 0.0, z: -0.6178457408525216, w: 0.786299332640184}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
