name: panda_cage_0054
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
          dimensions: [0.1, 0.1, 0.238]
      primitive_poses:
        - position: {x: 0.524, y: 0.235, z: 0.119}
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
          dimensions: [0.392, 0.497, 0.02]
        - type: box
          dimensions: [0.392, 0.497, 0.02]
        - type: box
          dimensions: [0.02, 0.497, 0.335]
        - type: box
          dimensions: [0.372, 0.02, 0.335]
        - type: box
          dimensions: [0.372, 0.02, 0.335]
        - type: box
          dimensions: [0.02, 0.119, 0.335]
        - type: box
          dimensions: [0.02, 0.049, 0.335]
        - type: box
          dimensions: [0.02, 0.29, 0.027]
        - type: box
          dimensions: [0.02, 0.29, 0.03]
      primitive_poses:
        - position: {x: 0.524, y: 0.235, z: 0.248}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.524, y: 0.235, z: 0.603}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.711, y: 0.235, z: 0.426}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.514, y: -0.003, z: 0.426}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.514, y: 0.474, z: 0.426}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.338, y: 0.066, z: 0.426}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.338, y: 0.44, z: 0.426}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.338, y: 0.271, z: 0.272}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.338, y: 0.271, z: 0.579}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
