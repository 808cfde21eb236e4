name: panda_cage_0087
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
          dimensions: [0.1, 0.1, 0.147]
      primitive_poses:
        - position: {x: 0.529, y: -0.234, z: 0.074}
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
          dimensions: [0.367, 0.496, 0.02]
        - type: box
          dimensions: [0.367, 0.496, 0.02]
        - type: box
          dimensions: [0.02, 0.496, 0.305]
        - type: box
          dimensions: [0.347, 0.02, 0.305]
        - type: box
          dimensions: [0.347, 0.02, 0.305]
        - type: box
          dimensions: [0.02, 0.073, 0.305]
        - type: box
          dimensions: [0.02, 0.054, 0.305]
        - type: box
          dimensions: [0.02, 0.329, 0.022]
        - type: box
          dimensions: [0.02, 0.329, 0.025]
      primitive_poses:
        - position: {x: 0.529, y: -0.234, z: 0.157}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.529, y: -0.234, z: 0.482}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.702, y: -0.234, z: 0.32}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.519, y: -0.471, z: 0.32}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.519, y: 0.004, z: 0.32}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.355, y: -0.425, z: 0.32}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.355, y: -0.033, z: 0.32}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.355, y: -0.224, z: 0.178}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.355, y: -0.224, z: 0.46}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
