name: panda_cage_0066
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
          dimensions: [0.1, 0.1, 0.276]
      primitive_poses:
        - position: {x: 0.57, y: -0.113, z: 0.138}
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
          dimensions: [0.397, 0.442, 0.02]
        - type: box
          dimensions: [0.397, 0.442, 0.02]
        - type: box
          dimensions: [0.02, 0.442, 0.321]
        - type: box
          dimensions: [0.377, 0.02, 0.321]
        - type: box
          dimensions: [0.377, 0.02, 0.321]
        - type: box
          dimensions: [0.02, 0.037, 0.321]
        - type: box
          dimensions: [0.02, 0.049, 0.321]
        - type: box
          dimensions: [0.02, 0.315, 0.025]
        - type: box
          dimensions: [0.02, 0.315, 0.033]
      primitive_poses:
        - position: {x: 0.57, y: -0.113, z: 0.286}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.57, y: -0.113, z: 0.627}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.758, y: -0.113, z: 0.456}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.56, y: -0.324, z: 0.456}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.56, y: 0.098, z: 0.456}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.381, y: -0.295, z: 0.456}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.381, y: 0.063, z: 0.456}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.381, y: -0.119, z: 0.308}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.381, y: -0.119, z: 0.6}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
