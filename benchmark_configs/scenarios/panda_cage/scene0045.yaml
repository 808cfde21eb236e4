name: panda_cage_0045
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
          dimensions: [0.1, 0.1, 0.188]
      primitive_poses:
        - position: {x: 0.579, y: 0.131, z: 0.094}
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
          dimensions: [0.34, 0.45, 0.02]
        - type: box
          dimensions: [0.34, 0.45, 0.02]
        - type: box
          dimensions: [0.02, 0.45, 0.342]
        - type: box
          dimensions: [0.32, 0.02, 0.342]
        - type: box
          dimensions: [0.32, 0.02, 0.342]
        - type: box
          dimensions: [0.02, 0.072, 0.342]
        - type: box
          dimensions: [0.02, 0.052, 0.342]
        - type: box
          dimensions: [0.02, 0.286, 0.053]
        - type: box
          dimensions: [0.02, 0.286, 0.056]
      primitive_poses:
        - position: {x: 0.579, y: 0.131, z: 0.198}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.579, y: 0.131, z: 0.561}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.739, y: 0.131, z: 0.379}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.569, y: -0.084, z: 0.379}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.569, y: 0.346, z: 0.379}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.419, y: -0.038, z: 0.379}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.419, y: 0.31, z: 0.379}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.419, y: 0.141, z: 0.235}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.419, y: 0.141, z: 0.523}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
