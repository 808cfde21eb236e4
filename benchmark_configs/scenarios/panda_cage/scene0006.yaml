name: panda_cage_0006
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
          dimensions: [0.1, 0.1, 0.237]
      primitive_poses:
        - position: {x: 0.566, y: -0.222, z: 0.118}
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
          dimensions: [0.379, 0.488, 0.02]
        - type: box
          dimensions: [0.379, 0.488, 0.02]
        - type: box
          dimensions: [0.02, 0.488, 0.318]
        - type: box
          dimensions: [0.359, 0.02, 0.318]
        - type: box
          dimensions: [0.359, 0.02, 0.318]
        - type: box
          dimensions: [0.02, 0.09, 0.318]
        - type: box
          dimensions: [0.02, 0.032, 0.318]
        - type: box
          dimensions: [0.02, 0.327, 0.046]
        - type: box
          dimensions: [0.02, 0.327, 0.047]
      primitive_poses:
        - position: {x: 0.566, y: -0.222, z: 0.247}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.566, y: -0.222, z: 0.585}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.746, y: -0.222, z: 0.416}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.556, y: -0.456, z: 0.416}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.556, y: 0.013, z: 0.416}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.387, y: -0.401, z: 0.416}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.387, y: -0.013, z: 0.416}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.387, y: -0.192, z: 0.28}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.387, y: -0.192, z: 0.552}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
