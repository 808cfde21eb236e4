name: panda_cage_0032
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
          dimensions: [0.1, 0.1, 0.311]
      primitive_poses:
        - position: {x: 0.539, y: -0.14, z: 0.155}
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
          dimensions: [0.373, 0.432, 0.02]
        - type: box
          dimensions: [0.373, 0.432, 0.02]
        - type: box
          dimensions: [0.02, 0.432, 0.317]
        - type: box
          dimensions: [0.353, 0.02, 0.317]
        - type: box
          dimensions: [0.353, 0.02, 0.317]
        - type: box
          dimensions: [0.02, 0.036, 0.317]
        - type: box
          dimensions: [0.02, 0.049, 0.317]
        - type: box
          dimensions: [0.02, 0.307, 0.025]
        - type: box
          dimensions: [0.02, 0.307, 0.021]
      primitive_poses:
        - position: {x: 0.539, y: -0.14, z: 0.321}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.539, y: -0.14, z: 0.658}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.715, y: -0.14, z: 0.489}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.529, y: -0.346, z: 0.489}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.529, y: 0.066, z: 0.489}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.362, y: -0.318, z: 0.489}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.362, y: 0.032, z: 0.489}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.362, y: -0.146, z: 0.343}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.362, y: -0.146, z: 0.637}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
