name: panda_cage_0049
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
          dimensions: [0.1, 0.1, 0.245]
      primitive_poses:
        - position: {x: 0.508, y: -0.204, z: 0.123}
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
          dimensions: [0.368, 0.43, 0.02]
        - type: box
          dimensions: [0.368, 0.43, 0.02]
        - type: box
          dimensions: [0.02, 0.43, 0.304]
        - type: box
          dimensions: [0.348, 0.02, 0.304]
        - type: box
          dimensions: [0.348, 0.02, 0.304]
        - type: box
          dimensions: [0.02, 0.02, 0.304]
        - type: box
          dimensions: [0.02, 0.041, 0.304]
        - type: box
          dimensions: [0.02, 0.329, 0.04]
        - type: box
          dimensions: [0.02, 0.329, 0.029]
      primitive_poses:
        - position: {x: 0.508, y: -0.204, z: 0.255}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.508, y: -0.204, z: 0.579}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.681, y: -0.204, z: 0.417}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.498, y: -0.409, z: 0.417}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.498, y: 0.001, z: 0.417}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.334, y: -0.389, z: 0.417}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.334, y: -0.029, z: 0.417}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.334, y: -0.214, z: 0.285}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.334, y: -0.214, z: 0.555}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
