name: panda_cage_0100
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
          dimensions: [0.1, 0.1, 0.263]
      primitive_poses:
        - position: {x: 0.611, y: -0.182, z: 0.132}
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
          dimensions: [0.414, 0.484, 0.02]
        - type: box
          dimensions: [0.414, 0.484, 0.02]
        - type: box
          dimensions: [0.02, 0.484, 0.354]
        - type: box
          dimensions: [0.394, 0.02, 0.354]
        - type: box
          dimensions: [0.394, 0.02, 0.354]
        - type: box
          dimensions: [0.02, 0.087, 0.354]
        - type: box
          dimensions: [0.02, 0.04, 0.354]
        - type: box
          dimensions: [0.02, 0.317, 0.033]
        - type: box
          dimensions: [0.02, 0.317, 0.044]
      primitive_poses:
        - position: {x: 0.611, y: -0.182, z: 0.273}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.611, y: -0.182, z: 0.647}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.808, y: -0.182, z: 0.46}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.601, y: -0.414, z: 0.46}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.601, y: 0.05, z: 0.46}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.414, y: -0.36, z: 0.46}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.414, y: 0.02, z: 0.46}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.414, y: -0.158, z: 0.299}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.414, y: -0.158, z: 0.615}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
