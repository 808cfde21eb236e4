name: panda_cage_0037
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
          dimensions: [0.1, 0.1, 0.314]
      primitive_poses:
        - position: {x: 0.537, y: 0.077, z: 0.157}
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
          dimensions: [0.414, 0.459, 0.02]
        - type: box
          dimensions: [0.414, 0.459, 0.02]
        - type: box
          dimensions: [0.02, 0.459, 0.316]
        - type: box
          dimensions: [0.394, 0.02, 0.316]
        - type: box
          dimensions: [0.394, 0.02, 0.316]
        - type: box
          dimensions: [0.02, 0.051, 0.316]
        - type: box
          dimensions: [0.02, 0.066, 0.316]
        - type: box
          dimensions: [0.02, 0.303, 0.021]
        - type: box
          dimensions: [0.02, 0.303, 0.072]
      primitive_poses:
        - position: {x: 0.537, y: 0.077, z: 0.324}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.537, y: 0.077, z: 0.66}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.734, y: 0.077, z: 0.492}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.527, y: -0.143, z: 0.492}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.527, y: 0.297, z: 0.492}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.34, y: -0.107, z: 0.492}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.34, y: 0.254, z: 0.492}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.34, y: 0.069, z: 0.345}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.34, y: 0.069, z: 0.614}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
