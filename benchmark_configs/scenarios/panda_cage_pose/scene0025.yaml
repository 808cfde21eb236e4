name: panda_cage_0025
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
          dimensions: [0.1, 0.1, 0.251]
      primitive_poses:
        - position: {x: 0.614, y: -0.2, z: 0.126}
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
          dimensions: [0.415, 0.454, 0.02]
        - type: box
          dimensions: [0.415, 0.454, 0.02]
        - type: box
          dimensions: [0.02, 0.454, 0.329]
        - type: box
          dimensions: [0.395, 0.02, 0.329]
        - type: box
          dimensions: [0.395, 0.02, 0.329]
        - type: box
          dimensions: [0.02, 0.036, 0.329]
        - type: box
          dimensions: [0.02, 0.086, 0.329]
        - type: box
          dimensions: [0.02, 0.292, 0.051]
        - type: box
          dimensions: [0.02, 0.292, 0.031]
      primitive_poses:
        - position: {x: 0.614, y: -0.2, z: 0.261}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.614, y: -0.2, z: 0.61}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.812, y: -0.2, z: 0.436}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.604, y: -0.417, z: 0.436}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.604, y: 0.017, z: 0.436}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.417, y: -0.389, z: 0.436}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.417, y: -0.036, z: 0.436}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.417, y: -0.225, z: 0.297}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.417, y: -0.225, z: 0.585}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
