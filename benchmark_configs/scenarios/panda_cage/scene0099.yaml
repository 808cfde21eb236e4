name: panda_cage_0099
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
          dimensions: [0.1, 0.1, 0.231]
      primitive_poses:
        - position: {x: 0.606, y: -0.141, z: 0.116}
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
          dimensions: [0.391, 0.434, 0.02]
        - type: box
          dimensions: [0.391, 0.434, 0.02]
        - type: box
          dimensions: [0.02, 0.434, 0.323]
        - type: box
          dimensions: [0.371, 0.02, 0.323]
        - type: box
          dimensions: [0.371, 0.02, 0.323]
        - type: box
          dimensions: [0.02, 0.026, 0.323]
        - type: box
          dimensions: [0.02, 0.084, 0.323]
        - type: box
          dimensions: [0.02, 0.285, 0.051]
        - type: box
          dimensions: [0.02, 0.285, 0.043]
      primitive_poses:
        - position: {x: 0.606, y: -0.141, z: 0.241}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.606, y: -0.141, z: 0.585}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.792, y: -0.141, z: 0.413}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.596, y: -0.348, z: 0.413}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.596, y: 0.067, z: 0.413}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.421, y: -0.325, z: 0.413}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.421, y: 0.015, z: 0.413}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.421, y: -0.169, z: 0.277}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.421, y: -0.169, z: 0.553}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
