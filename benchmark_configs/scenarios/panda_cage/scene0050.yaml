name: panda_cage_0050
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
          dimensions: [0.1, 0.1, 0.254]
      primitive_poses:
        - position: {x: 0.587, y: 0.142, z: 0.127}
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
          dimensions: [0.391, 0.361, 0.02]
        - type: box
          dimensions: [0.391, 0.361, 0.02]
        - type: box
          dimensions: [0.02, 0.361, 0.333]
        - type: box
          dimensions: [0.371, 0.02, 0.333]
        - type: box
          dimensions: [0.371, 0.02, 0.333]
        - type: box
          dimensions: [0.02, 0.037, 0.333]
        - type: box
          dimensions: [0.02, 0.063, 0.333]
        - type: box
          dimensions: [0.02, 0.22, 0.093]
        - type: box
          dimensions: [0.02, 0.22, 0.041]
      primitive_poses:
        - position: {x: 0.587, y: 0.142, z: 0.264}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.587, y: 0.142, z: 0.617}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.773, y: 0.142, z: 0.441}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.577, y: -0.028, z: 0.441}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.577, y: 0.313, z: 0.441}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.401, y: 0.0, z: 0.441}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.401, y: 0.271, z: 0.441}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.401, y: 0.129, z: 0.321}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.401, y: 0.129, z: 0.587}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
