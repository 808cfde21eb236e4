name: panda_cage_0021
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
          dimensions: [0.1, 0.1, 0.239]
      primitive_poses:
        - position: {x: 0.566, y: -0.207, z: 0.119}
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
          dimensions: [0.384, 0.46, 0.02]
        - type: box
          dimensions: [0.384, 0.46, 0.02]
        - type: box
          dimensions: [0.02, 0.46, 0.345]
        - type: box
          dimensions: [0.364, 0.02, 0.345]
        - type: box
          dimensions: [0.364, 0.02, 0.345]
        - type: box
          dimensions: [0.02, 0.052, 0.345]
        - type: box
          dimensions: [0.02, 0.049, 0.345]
        - type: box
          dimensions: [0.02, 0.319, 0.029]
        - type: box
          dimensions: [0.02, 0.319, 0.073]
      primitive_poses:
        - position: {x: 0.566, y: -0.207, z: 0.249}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.566, y: -0.207, z: 0.614}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.748, y: -0.207, z: 0.431}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.556, y: -0.427, z: 0.431}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.556, y: 0.013, z: 0.431}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.384, y: -0.391, z: 0.431}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.384, y: -0.022, z: 0.431}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.384, y: -0.206, z: 0.273}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.384, y: -0.206, z: 0.567}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
