name: panda_cage_0020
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
          dimensions: [0.1, 0.1, 0.274]
      primitive_poses:
        - position: {x: 0.557, y: 0.026, z: 0.137}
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
          dimensions: [0.382, 0.385, 0.02]
        - type: box
          dimensions: [0.382, 0.385, 0.02]
        - type: box
          dimensions: [0.02, 0.385, 0.325]
        - type: box
          dimensions: [0.362, 0.02, 0.325]
        - type: box
          dimensions: [0.362, 0.02, 0.325]
        - type: box
          dimensions: [0.02, 0.065, 0.325]
        - type: box
          dimensions: [0.02, 0.032, 0.325]
        - type: box
          dimensions: [0.02, 0.248, 0.037]
        - type: box
          dimensions: [0.02, 0.248, 0.097]
      primitive_poses:
        - position: {x: 0.557, y: 0.026, z: 0.284}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.557, y: 0.026, z: 0.629}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.738, y: 0.026, z: 0.457}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.547, y: -0.156, z: 0.457}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.547, y: 0.209, z: 0.457}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.376, y: -0.114, z: 0.457}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.376, y: 0.183, z: 0.457}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.376, y: 0.043, z: 0.313}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.376, y: 0.043, z: 0.571}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
