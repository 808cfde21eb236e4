name: panda_cage_0014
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
          dimensions: [0.1, 0.1, 0.218]
      primitive_poses:
        - position: {x: 0.552, y: 0.218, z: 0.109}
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
          dimensions: [0.362, 0.492, 0.02]
        - type: box
          dimensions: [0.362, 0.492, 0.02]
        - type: box
          dimensions: [0.02, 0.492, 0.311]
        - type: box
          dimensions: [0.342, 0.02, 0.311]
        - type: box
          dimensions: [0.342, 0.02, 0.311]
        - type: box
          dimensions: [0.02, 0.085, 0.311]
        - type: box
          dimensions: [0.02, 0.042, 0.311]
        - type: box
          dimensions: [0.02, 0.325, 0.024]
        - type: box
          dimensions: [0.02, 0.325, 0.044]
      primitive_poses:
        - position: {x: 0.552, y: 0.218, z: 0.228}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.552, y: 0.218, z: 0.56}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.722, y: 0.218, z: 0.394}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.542, y: -0.018, z: 0.394}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.542, y: 0.454, z: 0.394}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.381, y: 0.035, z: 0.394}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.381, y: 0.423, z: 0.394}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.381, y: 0.24, z: 0.251}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.381, y: 0.24, z: 0.528}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
