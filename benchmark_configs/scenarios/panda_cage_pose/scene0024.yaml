name: panda_cage_0024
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
          dimensions: [0.1, 0.1, 0.275]
      primitive_poses:
        - position: {x: 0.556, y: 0.081, z: 0.138}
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
          dimensions: [0.417, 0.359, 0.02]
        - type: box
          dimensions: [0.417, 0.359, 0.02]
        - type: box
          dimensions: [0.02, 0.359, 0.307]
        - type: box
          dimensions: [0.397, 0.02, 0.307]
        - type: box
          dimensions: [0.397, 0.02, 0.307]
        - type: box
          dimensions: [0.02, 0.026, 0.307]
        - type: box
          dimensions: [0.02, 0.032, 0.307]
        - type: box
          dimensions: [0.02, 0.261, 0.039]
        - type: box
          dimensions: [0.02, 0.261, 0.069]
      primitive_poses:
        - position: {x: 0.556, y: 0.081, z: 0.285}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.556, y: 0.081, z: 0.613}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.754, y: 0.081, z: 0.449}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.546, y: -0.089, z: 0.449}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.546, y: 0.25, z: 0.449}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.358, y: -0.066, z: 0.449}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.358, y: 0.224, z: 0.449}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.358, y: 0.078, z: 0.315}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.358, y: 0.078, z: 0.568}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
