name: panda_cage_0095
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
          dimensions: [0.1, 0.1, 0.291]
      primitive_poses:
        - position: {x: 0.55, y: 0.162, z: 0.145}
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
          dimensions: [0.36, 0.492, 0.02]
        - type: box
          dimensions: [0.36, 0.492, 0.02]
        - type: box
          dimensions: [0.02, 0.492, 0.347]
        - type: box
          dimensions: [0.34, 0.02, 0.347]
        - type: box
          dimensions: [0.34, 0.02, 0.347]
        - type: box
          dimensions: [0.02, 0.056, 0.347]
        - type: box
          dimensions: [0.02, 0.093, 0.347]
        - type: box
          dimensions: [0.02, 0.303, 0.083]
        - type: box
          dimensions: [0.02, 0.303, 0.032]
      primitive_poses:
        - position: {x: 0.55, y: 0.162, z: 0.301}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.55, y: 0.162, z: 0.668}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.72, y: 0.162, z: 0.484}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.54, y: -0.074, z: 0.484}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.54, y: 0.398, z: 0.484}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.38, y: -0.036, z: 0.484}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.38, y: 0.342, z: 0.484}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.38, y: 0.144, z: 0.353}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.38, y: 0.144, z: 0.642}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
