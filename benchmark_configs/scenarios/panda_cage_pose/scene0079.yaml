name: panda_cage_0079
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
          dimensions: [0.1, 0.1, 0.181]
      primitive_poses:
        - position: {x: 0.546, y: -0.145, z: 0.09}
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
          dimensions: [0.373, 0.488, 0.02]
        - type: box
          dimensions: [0.373, 0.488, 0.02]
        - type: box
          dimensions: [0.02, 0.488, 0.351]
        - type: box
          dimensions: [0.353, 0.02, 0.351]
        - type: box
          dimensions: [0.353, 0.02, 0.351]
        - type: box
          dimensions: [0.02, 0.078, 0.351]
        - type: box
          dimensions: [0.02, 0.072, 0.351]
        - type: box
          dimensions: [0.02, 0.298, 0.064]
        - type: box
          dimensions: [0.02, 0.298, 0.04]
      primitive_poses:
        - position: {x: 0.546, y: -0.145, z: 0.191}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.546, y: -0.145, z: 0.562}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.723, y: -0.145, z: 0.376}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.536, y: -0.379, z: 0.376}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.536, y: 0.089, z: 0.376}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.37, y: -0.33, z: 0.376}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.37, y: 0.043, z: 0.376}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.37, y: -0.142, z: 0.233}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.37, y: -0.142, z: 0.532}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
