name: panda_cage_0022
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
          dimensions: [0.1, 0.1, 0.244]
      primitive_poses:
        - position: {x: 0.501, y: -0.224, z: 0.122}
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
          dimensions: [0.419, 0.419, 0.02]
        - type: box
          dimensions: [0.419, 0.419, 0.02]
        - type: box
          dimensions: [0.02, 0.419, 0.296]
        - type: box
          dimensions: [0.399, 0.02, 0.296]
        - type: box
          dimensions: [0.399, 0.02, 0.296]
        - type: box
          dimensions: [0.02, 0.068, 0.296]
        - type: box
          dimensions: [0.02, 0.076, 0.296]
        - type: box
          dimensions: [0.02, 0.234, 0.024]
        - type: box
          dimensions: [0.02, 0.234, 0.062]
      primitive_poses:
        - position: {x: 0.501, y: -0.224, z: 0.254}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.501, y: -0.224, z: 0.57}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.7, y: -0.224, z: 0.412}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.491, y: -0.424, z: 0.412}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.491, y: -0.025, z: 0.412}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.301, y: -0.38, z: 0.412}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.301, y: -0.073, z: 0.412}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.301, y: -0.229, z: 0.276}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.301, y: -0.229, z: 0.529}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
