name: panda_cage_0047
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
          dimensions: [0.1, 0.1, 0.296]
      primitive_poses:
        - position: {x: 0.602, y: -0.207, z: 0.148}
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
          dimensions: [0.391, 0.473, 0.02]
        - type: box
          dimensions: [0.391, 0.473, 0.02]
        - type: box
          dimensions: [0.02, 0.473, 0.312]
        - type: box
          dimensions: [0.371, 0.02, 0.312]
        - type: box
          dimensions: [0.371, 0.02, 0.312]
        - type: box
          dimensions: [0.02, 0.059, 0.312]
        - type: box
          dimensions: [0.02, 0.055, 0.312]
        - type: box
          dimensions: [0.02, 0.318, 0.021]
        - type: box
          dimensions: [0.02, 0.318, 0.022]
      primitive_poses:
        - position: {x: 0.602, y: -0.207, z: 0.306}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.602, y: -0.207, z: 0.638}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.788, y: -0.207, z: 0.472}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.592, y: -0.433, z: 0.472}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.592, y: 0.02, z: 0.472}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.417, y: -0.393, z: 0.472}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.417, y: -0.018, z: 0.472}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.417, y: -0.205, z: 0.326}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.417, y: -0.205, z: 0.617}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
