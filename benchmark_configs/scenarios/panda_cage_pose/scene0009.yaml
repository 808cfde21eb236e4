name: panda_cage_0009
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
          dimensions: [0.1, 0.1, 0.13]
      primitive_poses:
        - position: {x: 0.572, y: -0.236, z: 0.065}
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
          dimensions: [0.4, 0.409, 0.02]
        - type: box
          dimensions: [0.4, 0.409, 0.02]
        - type: box
          dimensions: [0.02, 0.409, 0.308]
        - type: box
          dimensions: [0.38, 0.02, 0.308]
        - type: box
          dimensions: [0.38, 0.02, 0.308]
        - type: box
          dimensions: [0.02, 0.023, 0.308]
        - type: box
          dimensions: [0.02, 0.047, 0.308]
        - type: box
          dimensions: [0.02, 0.298, 0.026]
        - type: box
          dimensions: [0.02, 0.298, 0.04]
      primitive_poses:
        - position: {x: 0.572, y: -0.236, z: 0.14}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.572, y: -0.236, z: 0.468}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.762, y: -0.236, z: 0.304}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.562, y: -0.43, z: 0.304}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.562, y: -0.042, z: 0.304}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.382, y: -0.409, z: 0.304}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.382, y: -0.075, z: 0.304}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.382, y: -0.248, z: 0.163}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.382, y: -0.248, z: 0.438}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
