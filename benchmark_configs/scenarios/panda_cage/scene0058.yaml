name: panda_cage_0058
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
          dimensions: [0.1, 0.1, 0.327]
      primitive_poses:
        - position: {x: 0.615, y: -0.054, z: 0.163}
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
          dimensions: [0.383, 0.469, 0.02]
        - type: box
          dimensions: [0.383, 0.469, 0.02]
        - type: box
          dimensions: [0.02, 0.469, 0.313]
        - type: box
          dimensions: [0.363, 0.02, 0.313]
        - type: box
          dimensions: [0.363, 0.02, 0.313]
        - type: box
          dimensions: [0.02, 0.075, 0.313]
        - type: box
          dimensions: [0.02, 0.054, 0.313]
        - type: box
          dimensions: [0.02, 0.3, 0.036]
        - type: box
          dimensions: [0.02, 0.3, 0.043]
      primitive_poses:
        - position: {x: 0.615, y: -0.054, z: 0.337}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.615, y: -0.054, z: 0.67}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.797, y: -0.054, z: 0.504}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.605, y: -0.279, z: 0.504}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.605, y: 0.17, z: 0.504}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.434, y: -0.231, z: 0.504}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.434, y: 0.134, z: 0.504}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.434, y: -0.043, z: 0.365}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.434, y: -0.043, z: 0.639}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
