name: panda_cage_0008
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
          dimensions: [0.1, 0.1, 0.221]
      primitive_poses:
        - position: {x: 0.516, y: -0.185, z: 0.111}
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
          dimensions: [0.415, 0.431, 0.02]
        - type: box
          dimensions: [0.415, 0.431, 0.02]
        - type: box
          dimensions: [0.02, 0.431, 0.335]
        - type: box
          dimensions: [0.395, 0.02, 0.335]
        - type: box
          dimensions: [0.395, 0.02, 0.335]
        - type: box
          dimensions: [0.02, 0.031, 0.335]
        - type: box
          dimensions: [0.02, 0.081, 0.335]
        - type: box
          dimensions: [0.02, 0.279, 0.071]
        - type: box
          dimensions: [0.02, 0.279, 0.055]
      primitive_poses:
        - position: {x: 0.516, y: -0.185, z: 0.231}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.516, y: -0.185, z: 0.586}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.713, y: -0.185, z: 0.408}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.506, y: -0.39, z: 0.408}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.506, y: 0.02, z: 0.408}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.318, y: -0.365, z: 0.408}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.318, y: -0.03, z: 0.408}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.318, y: -0.21, z: 0.277}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.318, y: -0.21, z: 0.548}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
