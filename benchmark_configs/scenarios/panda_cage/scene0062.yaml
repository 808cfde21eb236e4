name: panda_cage_0062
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
          dimensions: [0.1, 0.1, 0.175]
      primitive_poses:
        - position: {x: 0.536, y: 0.177, z: 0.087}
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
          dimensions: [0.343, 0.444, 0.02]
        - type: box
          dimensions: [0.343, 0.444, 0.02]
        - type: box
          dimensions: [0.02, 0.444, 0.361]
        - type: box
          dimensions: [0.323, 0.02, 0.361]
        - type: box
          dimensions: [0.323, 0.02, 0.361]
        - type: box
          dimensions: [0.02, 0.057, 0.361]
        - type: box
          dimensions: [0.02, 0.06, 0.361]
        - type: box
          dimensions: [0.02, 0.288, 0.116]
        - type: box
          dimensions: [0.02, 0.288, 0.023]
      primitive_poses:
        - position: {x: 0.536, y: 0.177, z: 0.185}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.536, y: 0.177, z: 0.565}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.698, y: 0.177, z: 0.375}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.526, y: -0.035, z: 0.375}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.526, y: 0.389, z: 0.375}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.374, y: 0.003, z: 0.375}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.374, y: 0.349, z: 0.375}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.374, y: 0.175, z: 0.253}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.374, y: 0.175, z: 0.544}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
