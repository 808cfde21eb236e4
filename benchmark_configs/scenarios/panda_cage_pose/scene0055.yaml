name: panda_cage_0055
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
          dimensions: [0.1, 0.1, 0.275]
      primitive_poses:
        - position: {x: 0.584, y: 0.217, z: 0.137}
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
          dimensions: [0.396, 0.342, 0.02]
        - type: box
          dimensions: [0.396, 0.342, 0.02]
        - type: box
          dimensions: [0.02, 0.342, 0.312]
        - type: box
          dimensions: [0.376, 0.02, 0.312]
        - type: box
          dimensions: [0.376, 0.02, 0.312]
        - type: box
          dimensions: [0.02, 0.024, 0.312]
        - type: box
          dimensions: [0.02, 0.034, 0.312]
        - type: box
          dimensions: [0.02, 0.244, 0.093]
        - type: box
          dimensions: [0.02, 0.244, 0.025]
      primitive_poses:
        - position: {x: 0.584, y: 0.217, z: 0.285}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.584, y: 0.217, z: 0.617}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.772, y: 0.217, z: 0.451}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.574, y: 0.056, z: 0.451}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.574, y: 0.378, z: 0.451}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.396, y: 0.078, z: 0.451}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.396, y: 0.352, z: 0.451}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.396, y: 0.213, z: 0.341}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.396, y: 0.213, z: 0.594}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
