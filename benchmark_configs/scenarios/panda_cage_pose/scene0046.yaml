name: panda_cage_0046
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
          dimensions: [0.1, 0.1, 0.266]
      primitive_poses:
        - position: {x: 0.522, y: -0.19, z: 0.133}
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
          dimensions: [0.417, 0.451, 0.02]
        - type: box
          dimensions: [0.417, 0.451, 0.02]
        - type: box
          dimensions: [0.02, 0.451, 0.31]
        - type: box
          dimensions: [0.397, 0.02, 0.31]
        - type: box
          dimensions: [0.397, 0.02, 0.31]
        - type: box
          dimensions: [0.02, 0.042, 0.31]
        - type: box
          dimensions: [0.02, 0.087, 0.31]
        - type: box
          dimensions: [0.02, 0.282, 0.021]
        - type: box
          dimensions: [0.02, 0.282, 0.064]
      primitive_poses:
        - position: {x: 0.522, y: -0.19, z: 0.276}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.522, y: -0.19, z: 0.605}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.721, y: -0.19, z: 0.441}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.512, y: -0.405, z: 0.441}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.512, y: 0.026, z: 0.441}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.323, y: -0.374, z: 0.441}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.323, y: -0.027, z: 0.441}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.323, y: -0.212, z: 0.296}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.323, y: -0.212, z: 0.563}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
