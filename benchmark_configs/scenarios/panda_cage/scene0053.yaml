name: panda_cage_0053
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
          dimensions: [0.1, 0.1, 0.201]
      primitive_poses:
        - position: {x: 0.599, y: -0.169, z: 0.101}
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
          dimensions: [0.418, 0.463, 0.02]
        - type: box
          dimensions: [0.418, 0.463, 0.02]
        - type: box
          dimensions: [0.02, 0.463, 0.351]
        - type: box
          dimensions: [0.398, 0.02, 0.351]
        - type: box
          dimensions: [0.398, 0.02, 0.351]
        - type: box
          dimensions: [0.02, 0.041, 0.351]
        - type: box
          dimensions: [0.02, 0.092, 0.351]
        - type: box
          dimensions: [0.02, 0.29, 0.08]
        - type: box
          dimensions: [0.02, 0.29, 0.021]
      primitive_poses:
        - position: {x: 0.599, y: -0.169, z: 0.211}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.599, y: -0.169, z: 0.582}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.798, y: -0.169, z: 0.397}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.589, y: -0.391, z: 0.397}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.589, y: 0.052, z: 0.397}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.401, y: -0.36, z: 0.397}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.401, y: -0.004, z: 0.397}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.401, y: -0.195, z: 0.261}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.401, y: -0.195, z: 0.562}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
