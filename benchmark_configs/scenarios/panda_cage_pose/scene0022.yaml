name: panda_cage_0022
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
          dimensions: [0.1, 0.1, 0.138]
      primitive_poses:
        - position: {x: 0.582, y: -0.026, z: 0.069}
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
          dimensions: [0.353, 0.427, 0.02]
        - type: box
          dimensions: [0.353, 0.427, 0.02]
        - type: box
          dimensions: [0.02, 0.427, 0.369]
        - type: box
          dimensions: [0.333, 0.02, 0.369]
        - type: box
          dimensions: [0.333, 0.02, 0.369]
        - type: box
          dimensions: [0.02, 0.028, 0.369]
        - type: box
          dimensions: [0.02, 0.076, 0.369]
        - type: box
          dimensions: [0.02, 0.283, 0.105]
        - type: box
          dimensions: [0.02, 0.283, 0.023]
      primitive_poses:
        - position: {x: 0.582, y: -0.026, z: 0.148}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.582, y: -0.026, z: 0.537}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.749, y: -0.026, z: 0.343}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.572, y: -0.23, z: 0.343}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.572, y: 0.177, z: 0.343}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.415, y: -0.206, z: 0.343}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.415, y: 0.13, z: 0.343}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.415, y: -0.05, z: 0.211}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.415, y: -0.05, z: 0.516}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
