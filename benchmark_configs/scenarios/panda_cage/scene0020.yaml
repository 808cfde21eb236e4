name: panda_cage_0020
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
          dimensions: [0.1, 0.1, 0.26]
      primitive_poses:
        - position: {x: 0.603, y: 0.24, z: 0.13}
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
          dimensions: [0.4, 0.42, 0.02]
        - type: box
          dimensions: [0.4, 0.42, 0.02]
        - type: box
          dimensions: [0.02, 0.42, 0.317]
        - type: box
          dimensions: [0.38, 0.02, 0.317]
        - type: box
          dimensions: [0.38, 0.02, 0.317]
        - type: box
          dimensions: [0.02, 0.029, 0.317]
        - type: box
          dimensions: [0.02, 0.063, 0.317]
        - type: box
          dimensions: [0.02, 0.288, 0.026]
        - type: box
          dimensions: [0.02, 0.288, 0.02]
      primitive_poses:
        - position: {x: 0.603, y: 0.24, z: 0.27}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.603, y: 0.24, z: 0.607}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.793, y: 0.24, z: 0.438}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.593, y: 0.04, z: 0.438}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.593, y: 0.44, z: 0.438}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.413, y: 0.065, z: 0.438}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.413, y: 0.399, z: 0.438}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.413, y: 0.223, z: 0.293}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.413, y: 0.223, z: 0.586}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
