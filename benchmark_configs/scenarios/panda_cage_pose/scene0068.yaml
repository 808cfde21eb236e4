name: panda_cage_0068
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
          dimensions: [0.1, 0.1, 0.167]
      primitive_poses:
        - position: {x: 0.562, y: 0.07, z: 0.084}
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
          dimensions: [0.34, 0.5, 0.02]
        - type: box
          dimensions: [0.34, 0.5, 0.02]
        - type: box
          dimensions: [0.02, 0.5, 0.344]
        - type: box
          dimensions: [0.32, 0.02, 0.344]
        - type: box
          dimensions: [0.32, 0.02, 0.344]
        - type: box
          dimensions: [0.02, 0.081, 0.344]
        - type: box
          dimensions: [0.02, 0.053, 0.344]
        - type: box
          dimensions: [0.02, 0.327, 0.047]
        - type: box
          dimensions: [0.02, 0.327, 0.025]
      primitive_poses:
        - position: {x: 0.562, y: 0.07, z: 0.177}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.562, y: 0.07, z: 0.542}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.722, y: 0.07, z: 0.36}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.552, y: -0.169, z: 0.36}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.552, y: 0.31, z: 0.36}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.402, y: -0.119, z: 0.36}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.402, y: 0.274, z: 0.36}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.402, y: 0.084, z: 0.211}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.402, y: 0.084, z: 0.519}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
