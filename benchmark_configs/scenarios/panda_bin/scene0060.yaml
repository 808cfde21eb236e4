name: panda_bin_0060
fixed_frame_transforms:
  []
robot_state:
  joint_state:
    name: []
    position: []
world:
  collision_objects:
    - id: robot_pedestal
      header: {frame_id: panda_link0}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.22, 0.22, 0.599]
      primitive_poses:
        - position: {x: 0.0, y: 0.0, z: -0.301}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: bin_table
      header: {frame_id: panda_link0}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.57, 0.424, 0.05]
      primitive_poses:
        - position: {x: 0.568, y: 0.283, z: -0.127}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: bin
      header: {frame_id: panda_link0}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.5, 0.354, 0.015]
        - type: box
          dimensions: [0.015, 0.354, 0.245]
        - type: box
          dimensions: [0.015, 0.354, 0.245]
        - type: box
          dimensions: [0.47, 0.015, 0.245]
        - type: box
          dimensions: [0.47, 0.015, 0.245]
      primitive_poses:
        - position: {x: 0.568, y: 0.283, z: -0.094}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.325, y: 0.283, z: 0.036}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.81, y: 0.283, z: 0.036}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.568, y: 0.113, z: 0.036}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.568, y: 0.452, z: 0.036}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: part_0
      header: {frame_id: panda_link0}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.052, 0.041, 0.047]
      primitive_poses:
        - position: {x: 0.603, y: 0.336, z: -0.063}
          orientation: {x: 0.0, y: 0.0, z: -0.19768916504590728, w: 0.9802647571056771}
      meshes:
        []
      mesh_poses:
        []
    - id: part_1
      header: {frame_id: panda_link0}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.063, 0.088, 0.031]
      primitive_poses:
        - position: {x: 0.546, y: 0.276, z: -0.071}
          orientation: {x: 0.0, y: 0.0, z: 0.4759113823183197, w: 0.879493238279787}
      meshes:
        []
      mesh_poses:
        []
    - id: part_2
      header: {frame_id: panda_link0}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.058, 0.065, 0.066]
      primitive_poses:
        - position: {x: 0.711, y: 0.358, z: -0.054}
          orientation: {x: 0.0, y: 0.0, z: 0.3433674509300797, w: 0.9392011465292083}
      meshes:
        []
      mesh_poses:
        []
    - id: part_3
      header: {frame_id: panda_link0}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.066, 0.084, 0.053]
      primitive_poses:
        - position: {x: 0.383, y: 0.365, z: -0.06}
          orientation: {x: 0.0, y: 0.0, z: -0.49818130713505465, w: 0.8670728834539853}
      meshes:
        []
      mesh_poses:
        []
    - id: tray
      header: {frame_id: panda_link0}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.3, 0.24, 0.03]
        - type: box
          dimensions: [0.06, 0.06, 0.629]
      primitive_poses:
        - position: {x: 0.358, y: -0.319, z: 0.044}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.358, y: -0.319, z: -0.285}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
