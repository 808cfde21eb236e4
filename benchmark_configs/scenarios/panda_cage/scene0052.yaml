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
          dimensions: [0.344, 0.407, 0.02]
        - type: box
          dimensions: [0.344, 0.407, 0.02]
        - type: box
          dimensions: [0.02, 0.407, 0.317]
        - type: box
          dimensions: [0.324, 0.02, 0.317]
        - type: box
          dimensions: [0.324, 0.02, 0.317]
        - type: box
          dimensions: [0.02, 0.02, 0.317]
        - type: box
          dimensions: [0.02, 0.053, 0.317]
        - type: box
          dimensions: [0.02, 0.294, 0.025]
        - type: box
          dimensions: [0.02, 0.294, 0.021]
      primitive_poses:
        - position: {x: 0.525, y: -0.216, z: 0.296}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.525, y: -0.216, z: 0.632}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.687, y: -0.216, z: 0.464}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.515, y: -0.41, z: 0.464}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.515, y: -0.023, z: 0.464}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.363, y: -0.39, z: 0.464}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.363, y: -0.059, z: 0.464}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.363, y: -0.233, z: 0.318}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.363, y: -0.233, z: 0.612}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
