name: panda_cage_0018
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
          dimensions: [0.1, 0.1, 0.219]
      primitive_poses:
        - position: {x: 0.586, y: -0.164, z: 0.11}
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
          dimensions: [0.372, 0.443, 0.02]
        - type: box
          dimensions: [0.372, 0.443, 0.02]
        - type: box
          dimensions: [0.02, 0.443, 0.312]
        - type: box
          dimensions: [0.352, 0.02, 0.312]
        - type: box
          dimensions: [0.352, 0.02, 0.312]
        - type: box
          dimensions: [0.02, 0.026, 0.312]
        - type: box
          dimensions: [0.02, 0.039, 0.312]
        - type: box
          dimensions: [0.02, 0.337, 0.028]
        - type: box
          dimensions: [0.02, 0.337, 0.048]
      primitive_poses:
        - position: {x: 0.586, y: -0.164, z: 0.229}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.586, y: -0.164, z: 0.561}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.762, y: -0.164, z: 0.395}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.576, y: -0.375, z: 0.395}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.576, y: 0.048, z: 0.395}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.41, y: -0.352, z: 0.395}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.41, y: 0.018, z: 0.395}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.41, y: -0.17, z: 0.253}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.41, y: -0.17, z: 0.527}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
