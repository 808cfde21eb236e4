name: panda_cage_0052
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
          dimensions: [0.1, 0.1, 0.286]
      primitive_poses:
        - position: {x: 0.525, y: -0.216, z: 0.143}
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
          dimensions: [0.344, 0.348, 0.02]
        - type: box
          dimensions: [0.344, 0.348, 0.02]
        - type: box
          dimensions: [0.02, 0.348, 0.277]
        - type: box
          dimensions: [0.324, 0.02, 0.277]
        - type: box
          dimensions: [0.324, 0.02, 0.277]
        - type: box
          dimensions: [0.02, 0.02, 0.277]
        - type: box
          dimensions: [0.02, 0.05, 0.277]
        - type: box
          dimensions: [0.02, 0.238, 0.021]
        - type: box
          dimensions: [0.02, 0.238, 0.02]
      primitive_poses:
        - position: {x: 0.525, y: -0.216, z: 0.296}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.525, y: -0.216, z: 0.592}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.687, y: -0.216, z: 0.444}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.515, y: -0.381, z: 0.444}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.515, y: -0.052, z: 0.444}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.363, y: -0.36, z: 0.444}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.363, y: -0.087, z: 0.444}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.363, y: -0.231, z: 0.316}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.363, y: -0.231, z: 0.572}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
