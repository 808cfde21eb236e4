name: panda_cage_0002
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
          dimensions: [0.1, 0.1, 0.267]
      primitive_poses:
        - position: {x: 0.598, y: 0.224, z: 0.133}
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
          dimensions: [0.38, 0.465, 0.02]
        - type: box
          dimensions: [0.38, 0.465, 0.02]
        - type: box
          dimensions: [0.02, 0.465, 0.309]
        - type: box
          dimensions: [0.36, 0.02, 0.309]
        - type: box
          dimensions: [0.36, 0.02, 0.309]
        - type: box
          dimensions: [0.02, 0.091, 0.309]
        - type: box
          dimensions: [0.02, 0.025, 0.309]
        - type: box
          dimensions: [0.02, 0.309, 0.02]
        - type: box
          dimensions: [0.02, 0.309, 0.02]
      primitive_poses:
        - position: {x: 0.598, y: 0.224, z: 0.277}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.598, y: 0.224, z: 0.606}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.778, y: 0.224, z: 0.442}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.588, y: 0.001, z: 0.442}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.588, y: 0.446, z: 0.442}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.418, y: 0.057, z: 0.442}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.418, y: 0.424, z: 0.442}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.418, y: 0.257, z: 0.297}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.418, y: 0.257, z: 0.586}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
