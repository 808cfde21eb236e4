name: panda_cage_0036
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
          dimensions: [0.1, 0.1, 0.227]
      primitive_poses:
        - position: {x: 0.515, y: -0.149, z: 0.113}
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
          dimensions: [0.419, 0.409, 0.02]
        - type: box
          dimensions: [0.419, 0.409, 0.02]
        - type: box
          dimensions: [0.02, 0.409, 0.297]
        - type: box
          dimensions: [0.399, 0.02, 0.297]
        - type: box
          dimensions: [0.399, 0.02, 0.297]
        - type: box
          dimensions: [0.02, 0.04, 0.297]
        - type: box
          dimensions: [0.02, 0.082, 0.297]
        - type: box
          dimensions: [0.02, 0.246, 0.027]
        - type: box
          dimensions: [0.02, 0.246, 0.034]
      primitive_poses:
        - position: {x: 0.515, y: -0.149, z: 0.237}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.515, y: -0.149, z: 0.554}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.714, y: -0.149, z: 0.395}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.505, y: -0.343, z: 0.395}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.505, y: 0.046, z: 0.395}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.316, y: -0.313, z: 0.395}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.316, y: -0.005, z: 0.395}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.316, y: -0.17, z: 0.26}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.316, y: -0.17, z: 0.527}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
