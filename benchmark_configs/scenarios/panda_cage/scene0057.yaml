name: panda_cage_0057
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
          dimensions: [0.1, 0.1, 0.217]
      primitive_poses:
        - position: {x: 0.503, y: 0.23, z: 0.109}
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
          dimensions: [0.4, 0.427, 0.02]
        - type: box
          dimensions: [0.4, 0.427, 0.02]
        - type: box
          dimensions: [0.02, 0.427, 0.319]
        - type: box
          dimensions: [0.38, 0.02, 0.319]
        - type: box
          dimensions: [0.38, 0.02, 0.319]
        - type: box
          dimensions: [0.02, 0.054, 0.319]
        - type: box
          dimensions: [0.02, 0.039, 0.319]
        - type: box
          dimensions: [0.02, 0.295, 0.029]
        - type: box
          dimensions: [0.02, 0.295, 0.026]
      primitive_poses:
        - position: {x: 0.503, y: 0.23, z: 0.227}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.503, y: 0.23, z: 0.566}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.693, y: 0.23, z: 0.397}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.493, y: 0.026, z: 0.397}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.493, y: 0.434, z: 0.397}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.313, y: 0.063, z: 0.397}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.313, y: 0.405, z: 0.397}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.313, y: 0.238, z: 0.252}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.313, y: 0.238, z: 0.543}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
