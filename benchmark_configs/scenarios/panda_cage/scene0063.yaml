name: panda_cage_0063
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
          dimensions: [0.1, 0.1, 0.146]
      primitive_poses:
        - position: {x: 0.613, y: -0.058, z: 0.073}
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
          dimensions: [0.359, 0.426, 0.02]
        - type: box
          dimensions: [0.359, 0.426, 0.02]
        - type: box
          dimensions: [0.02, 0.426, 0.339]
        - type: box
          dimensions: [0.339, 0.02, 0.339]
        - type: box
          dimensions: [0.339, 0.02, 0.339]
        - type: box
          dimensions: [0.02, 0.036, 0.339]
        - type: box
          dimensions: [0.02, 0.034, 0.339]
        - type: box
          dimensions: [0.02, 0.316, 0.021]
        - type: box
          dimensions: [0.02, 0.316, 0.041]
      primitive_poses:
        - position: {x: 0.613, y: -0.058, z: 0.156}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.613, y: -0.058, z: 0.515}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.783, y: -0.058, z: 0.336}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.603, y: -0.262, z: 0.336}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.603, y: 0.145, z: 0.336}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.444, y: -0.234, z: 0.336}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.444, y: 0.118, z: 0.336}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.444, y: -0.058, z: 0.177}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.444, y: -0.058, z: 0.485}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
