name: panda_bin_0008
fixed_frame_transforms:
  []
robot_state:
  joint_state:
    name: []
    position: []
world:
  collision_objects:
    - id: robot_pedestal
      header: {frame_id: panda_link0}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.22, 0.22, 0.599]
      primitive_poses:
        - position: {x: 0.0, y: 0.0, z: -0.301}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: bin_table
      header: {frame_id: panda_link0}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.515, 0.417, 0.05]
      primitive_poses:
        - position: {x: 0.467, y: 0.282, z: -0.102}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: bin
      header: {frame_id: panda_link0}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.445, 0.347, 0.015]
        - type: box
          dimensions: [0.015, 0.347, 0.212]
        - type: box
          dimensions: [0.015, 0.347, 0.212]
        - type: box
          dimensions: [0.415, 0.015, 0.212]
        - type: box
          dimensions: [0.415, 0.015, 0.212]
      primitive_poses:
        - position: {x: 0.467, y: 0.282, z: -0.069}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.252, y: 0.282, z: 0.044}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.682, y: 0.282, z: 0.044}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.467, y: 0.116, z: 0.044}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.467, y: 0.448, z: 0.044}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: part_0
      header: {frame_id: panda_link0}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.069, 0.082, 0.062]
      primitive_poses:
        - position: {x: 0.376, y: 0.232, z: -0.031}
          orientation: {x: 0.0, y: 0.0, z: 0.030995035071904133, w: 0.999519538478809}
      meshes:
        []
      mesh_poses:
        []
    - id: part_1
      header: {frame_id: panda_link0}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.042, 0.079, 0.068]
      primitive_poses:
        - position: {x: 0.469, y: 0.371, z: -0.028}
          orientation: {x: 0.0, y: 0.0, z: -0.621769498078836, w: 0.7832002880865101}
      meshes:
        []
      mesh_poses:
        []
    - id: part_2
      header: {frame_id: panda_link0}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.042, 0.068, 0.056]
      primitive_poses:
        - position: {x: 0.433, y: 0.24, z: -0.034}
          orientation: {x: 0.0, y: 0.0, z: -0.24498090758648497, w: 0.9695279031147593}
      meshes:
        []
      mesh_poses:
        []
    - id: part_3
      header: {frame_id: panda_link0}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.05, 0.075, 0.061]
      primitive_poses:
        - position: {x: 0.419, y: 0.354, z: -0.031}
          orientation: {x: 0.0, y: 0.0, z: 0.25224540863437805, w: 0.9676632956885756}
      meshes:
        []
      mesh_poses:
        []
    - id: part_4
      header: {frame_id: panda_link0}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.056, 0.068, 0.043]
      primitive_poses:
        - position: {x: 0.525, y: 0.352, z: -0.04}
          orientation: {x: 0.0, y: 0.0, z: -0.0878864653028853, w: 0.9961304980857502}
      meshes:
        []
      mesh_poses:
        []
    - id: tray
      header: {frame_id: panda_link0}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.3, 0.24, 0.03]
        - type: box
          dimensions: [0.06, 0.06, 0.618]
      primitive_poses:
        - position: {x: 0.367, y: -0.403, z: 0.033}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.367, y: -0.403, z: -0.291}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
