name: panda_cage_0086
fixed_frame_transforms:
  []
robot_state:
  joint_state:
    name: []
    position: []
world:
  collision_objects:
    - id: robot_table
      header: {frame_id: panda_link0}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [1.4, 1.4, 0.04]
      primitive_poses:
        - position: {x: 0.3, y: 0.0, z: -0.021}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: cage_stand
      header: {frame_id: panda_link0}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.1, 0.1, 0.169]
      primitive_poses:
        - position: {x: 0.504, y: 0.124, z: 0.084}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: cage
      header: {frame_id: panda_link0}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.368, 0.435, 0.02]
        - type: box
          dimensions: [0.368, 0.435, 0.02]
        - type: box
          dimensions: [0.02, 0.435, 0.338]
        - type: box
          dimensions: [0.348, 0.02, 0.338]
        - type: box
          dimensions: [0.348, 0.02, 0.338]
        - type: box
          dimensions: [0.02, 0.064, 0.338]
        - type: box
          dimensions: [0.02, 0.076, 0.338]
        - type: box
          dimensions: [0.02, 0.255, 0.026]
        - type: box
          dimensions: [0.02, 0.255, 0.104]
      primitive_poses:
        - position: {x: 0.504, y: 0.124, z: 0.179}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.504, y: 0.124, z: 0.537}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.679, y: 0.124, z: 0.358}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.494, y: -0.084, z: 0.358}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.494, y: 0.331, z: 0.358}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.33, y: -0.041, z: 0.358}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.33, y: 0.284, z: 0.358}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.33, y: 0.118, z: 0.201}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.33, y: 0.118, z: 0.475}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
