name: panda_cage_0034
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
          dimensions: [0.1, 0.1, 0.267]
      primitive_poses:
        - position: {x: 0.592, y: -0.218, z: 0.134}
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
          dimensions: [0.397, 0.34, 0.02]
        - type: box
          dimensions: [0.397, 0.34, 0.02]
        - type: box
          dimensions: [0.02, 0.34, 0.309]
        - type: box
          dimensions: [0.377, 0.02, 0.309]
        - type: box
          dimensions: [0.377, 0.02, 0.309]
        - type: box
          dimensions: [0.02, 0.036, 0.309]
        - type: box
          dimensions: [0.02, 0.027, 0.309]
        - type: box
          dimensions: [0.02, 0.238, 0.045]
        - type: box
          dimensions: [0.02, 0.238, 0.051]
      primitive_poses:
        - position: {x: 0.592, y: -0.218, z: 0.277}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.592, y: -0.218, z: 0.607}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.781, y: -0.218, z: 0.442}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.582, y: -0.378, z: 0.442}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.582, y: -0.057, z: 0.442}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.403, y: -0.35, z: 0.442}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.403, y: -0.081, z: 0.442}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.403, y: -0.213, z: 0.31}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.403, y: -0.213, z: 0.571}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
