name: panda_cage_0051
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
          dimensions: [0.1, 0.1, 0.25]
      primitive_poses:
        - position: {x: 0.597, y: 0.192, z: 0.125}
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
          dimensions: [0.347, 0.347, 0.02]
        - type: box
          dimensions: [0.347, 0.347, 0.02]
        - type: box
          dimensions: [0.02, 0.347, 0.28]
        - type: box
          dimensions: [0.327, 0.02, 0.28]
        - type: box
          dimensions: [0.327, 0.02, 0.28]
        - type: box
          dimensions: [0.02, 0.032, 0.28]
        - type: box
          dimensions: [0.02, 0.043, 0.28]
        - type: box
          dimensions: [0.02, 0.232, 0.029]
        - type: box
          dimensions: [0.02, 0.232, 0.047]
      primitive_poses:
        - position: {x: 0.597, y: 0.192, z: 0.26}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.597, y: 0.192, z: 0.56}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.761, y: 0.192, z: 0.41}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.587, y: 0.029, z: 0.41}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.587, y: 0.355, z: 0.41}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.434, y: 0.055, z: 0.41}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.434, y: 0.324, z: 0.41}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.434, y: 0.186, z: 0.284}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.434, y: 0.186, z: 0.526}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
