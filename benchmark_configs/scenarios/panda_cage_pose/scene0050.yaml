name: panda_cage_0050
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
          dimensions: [0.1, 0.1, 0.159]
      primitive_poses:
        - position: {x: 0.517, y: -0.197, z: 0.08}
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
          dimensions: [0.41, 0.472, 0.02]
        - type: box
          dimensions: [0.41, 0.472, 0.02]
        - type: box
          dimensions: [0.02, 0.472, 0.3]
        - type: box
          dimensions: [0.39, 0.02, 0.3]
        - type: box
          dimensions: [0.39, 0.02, 0.3]
        - type: box
          dimensions: [0.02, 0.07, 0.3]
        - type: box
          dimensions: [0.02, 0.028, 0.3]
        - type: box
          dimensions: [0.02, 0.334, 0.046]
        - type: box
          dimensions: [0.02, 0.334, 0.026]
      primitive_poses:
        - position: {x: 0.517, y: -0.197, z: 0.169}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.517, y: -0.197, z: 0.49}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.712, y: -0.197, z: 0.329}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.507, y: -0.423, z: 0.329}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.507, y: 0.029, z: 0.329}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.322, y: -0.379, z: 0.329}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.322, y: 0.004, z: 0.329}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.322, y: -0.177, z: 0.202}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.322, y: -0.177, z: 0.467}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
