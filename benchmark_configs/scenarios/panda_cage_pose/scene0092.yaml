name: panda_cage_0092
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
          dimensions: [0.1, 0.1, 0.23]
      primitive_poses:
        - position: {x: 0.515, y: 0.178, z: 0.115}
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
          dimensions: [0.416, 0.46, 0.02]
        - type: box
          dimensions: [0.416, 0.46, 0.02]
        - type: box
          dimensions: [0.02, 0.46, 0.361]
        - type: box
          dimensions: [0.396, 0.02, 0.361]
        - type: box
          dimensions: [0.396, 0.02, 0.361]
        - type: box
          dimensions: [0.02, 0.086, 0.361]
        - type: box
          dimensions: [0.02, 0.05, 0.361]
        - type: box
          dimensions: [0.02, 0.285, 0.05]
        - type: box
          dimensions: [0.02, 0.285, 0.063]
      primitive_poses:
        - position: {x: 0.515, y: 0.178, z: 0.24}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.515, y: 0.178, z: 0.621}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.713, y: 0.178, z: 0.431}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.505, y: -0.042, z: 0.431}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.505, y: 0.398, z: 0.431}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.317, y: 0.01, z: 0.431}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.317, y: 0.363, z: 0.431}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.317, y: 0.195, z: 0.276}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.317, y: 0.195, z: 0.579}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
