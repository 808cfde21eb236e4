name: panda_bin_0022
fixed_frame_transforms:
  []
robot_state:
  joint_state:
    name: []
    position: []
world:
  collision_objects:
    - id: robot_pedestal
      header: {frame_id: panda_link0}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.22, 0.22, 0.599]
      primitive_poses:
        - position: {x: 0.0, y: 0.0, z: -0.301}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: bin_table
      header: {frame_id: panda_link0}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.491, 0.488, 0.05]
      primitive_poses:
        - position: {x: 0.453, y: -0.269, z: -0.059}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: bin
      header: {frame_id: panda_link0}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.421, 0.418, 0.015]
        - type: box
          dimensions: [0.015, 0.418, 0.213]
        - type: box
          dimensions: [0.015, 0.418, 0.213]
        - type: box
          dimensions: [0.391, 0.015, 0.213]
        - type: box
          dimensions: [0.391, 0.015, 0.213]
      primitive_poses:
        - position: {x: 0.453, y: -0.269, z: -0.026}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.251, y: -0.269, z: 0.087}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.656, y: -0.269, z: 0.087}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.453, y: -0.471, z: 0.087}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.453, y: -0.068, z: 0.087}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: part_0
      header: {frame_id: panda_link0}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.067, 0.072, 0.033]
      primitive_poses:
        - position: {x: 0.52, y: -0.267, z: -0.002}
          orientation: {x: 0.0, y: 0.0, z: 0.4114095370019368, w: 0.9114505981477284}
      meshes:
        []
      mesh_poses:
        []
    - id: part_1
      header: {frame_id: panda_link0}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.062, 0.08, 0.053]
      primitive_poses:
        - position: {x: 0.338, y: -0.324, z: 0.007}
          orientation: {x: 0.0, y: 0.0, z: 0.36673773709355295, w: 0.9303243693419516}
      meshes:
        []
      mesh_poses:
        []
    - id: part_2
      header: {frame_id: panda_link0}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.073, 0.078, 0.061]
      primitive_poses:
        - position: {x: 0.359, y: -0.205, z: 0.012}
          orientation: {x: 0.0, y: 0.0, z: -0.08539586700669893, w: 0.9963471011139512}
      meshes:
        []
      mesh_poses:
        []
    - id: part_3
      header: {frame_id: panda_link0}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.071, 0.084, 0.062]
      primitive_poses:
        - position: {x: 0.46, y: -0.382, z: 0.012}
          orientation: {x: 0.0, y: 0.0, z: -0.5442543188380223, w: 0.8389202801376066}
      meshes:
        []
      mesh_poses:
        []
    - id: part_4
      header: {frame_id: panda_link0}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.068, 0.07, 0.032]
      primitive_poses:
        - position: {x: 0.584, y: -0.322, z: -0.003}
          orientation: {x: 0.0, y: 0.0, z: -0.49991445538358353, w: 0.866074787358768}
      meshes:
        []
      mesh_poses:
        []
    - id: tray
      header: {frame_id: panda_link0}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.3, 0.24, 0.03]
        - type: box
          dimensions: [0.06, 0.06, 0.673]
      primitive_poses:
        - position: {x: 0.368, y: 0.433, z: 0.088}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.368, y: 0.433, z: -0.263}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
