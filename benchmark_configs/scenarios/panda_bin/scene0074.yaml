name: panda_bin_0074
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
          dimensions: [0.481, 0.426, 0.05]
      primitive_poses:
        - position: {x: 0.473, y: -0.261, z: -0.224}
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
          dimensions: [0.411, 0.356, 0.015]
        - type: box
          dimensions: [0.015, 0.356, 0.198]
        - type: box
          dimensions: [0.015, 0.356, 0.198]
        - type: box
          dimensions: [0.381, 0.015, 0.198]
        - type: box
          dimensions: [0.381, 0.015, 0.198]
      primitive_poses:
        - position: {x: 0.473, y: -0.261, z: -0.191}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.275, y: -0.261, z: -0.084}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.671, y: -0.261, z: -0.084}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.473, y: -0.432, z: -0.084}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.473, y: -0.091, z: -0.084}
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
          dimensions: [0.056, 0.065, 0.064]
      primitive_poses:
        - position: {x: 0.385, y: -0.206, z: -0.152}
          orientation: {x: 0.0, y: 0.0, z: 0.006999942833473391, w: 0.9999755001000415}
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
          dimensions: [0.054, 0.08, 0.062]
      primitive_poses:
        - position: {x: 0.407, y: -0.265, z: -0.152}
          orientation: {x: 0.0, y: 0.0, z: 0.38849708675900285, w: 0.921449951749832}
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
          dimensions: [0.06, 0.06, 0.616]
      primitive_poses:
        - position: {x: 0.436, y: 0.324, z: 0.031}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.436, y: 0.324, z: -0.292}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
