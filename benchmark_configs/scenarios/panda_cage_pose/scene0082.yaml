name: panda_cage_0082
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
          dimensions: [0.1, 0.1, 0.187]
      primitive_poses:
        - position: {x: 0.571, y: -0.247, z: 0.093}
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
          dimensions: [0.39, 0.41, 0.02]
        - type: box
          dimensions: [0.39, 0.41, 0.02]
        - type: box
          dimensions: [0.02, 0.41, 0.341]
        - type: box
          dimensions: [0.37, 0.02, 0.341]
        - type: box
          dimensions: [0.37, 0.02, 0.341]
        - type: box
          dimensions: [0.02, 0.067, 0.341]
        - type: box
          dimensions: [0.02, 0.024, 0.341]
        - type: box
          dimensions: [0.02, 0.28, 0.056]
        - type: box
          dimensions: [0.02, 0.28, 0.033]
      primitive_poses:
        - position: {x: 0.571, y: -0.247, z: 0.197}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.571, y: -0.247, z: 0.558}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.756, y: -0.247, z: 0.377}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.561, y: -0.442, z: 0.377}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.561, y: -0.052, z: 0.377}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.386, y: -0.399, z: 0.377}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.386, y: -0.073, z: 0.377}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.386, y: -0.225, z: 0.235}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.386, y: -0.225, z: 0.531}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
