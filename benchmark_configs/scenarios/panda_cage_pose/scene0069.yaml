name: panda_cage_0069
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
          dimensions: [0.1, 0.1, 0.172]
      primitive_poses:
        - position: {x: 0.563, y: -0.227, z: 0.086}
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
          dimensions: [0.382, 0.495, 0.02]
        - type: box
          dimensions: [0.382, 0.495, 0.02]
        - type: box
          dimensions: [0.02, 0.495, 0.318]
        - type: box
          dimensions: [0.362, 0.02, 0.318]
        - type: box
          dimensions: [0.362, 0.02, 0.318]
        - type: box
          dimensions: [0.02, 0.116, 0.318]
        - type: box
          dimensions: [0.02, 0.036, 0.318]
        - type: box
          dimensions: [0.02, 0.303, 0.024]
        - type: box
          dimensions: [0.02, 0.303, 0.021]
      primitive_poses:
        - position: {x: 0.563, y: -0.227, z: 0.182}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.563, y: -0.227, z: 0.52}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.744, y: -0.227, z: 0.351}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.553, y: -0.465, z: 0.351}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.553, y: 0.011, z: 0.351}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.382, y: -0.397, z: 0.351}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.382, y: -0.018, z: 0.351}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.382, y: -0.187, z: 0.204}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.382, y: -0.187, z: 0.499}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
