name: panda_bin_0050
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
          dimensions: [0.459, 0.44, 0.05]
      primitive_poses:
        - position: {x: 0.455, y: -0.327, z: -0.152}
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
          dimensions: [0.389, 0.37, 0.015]
        - type: box
          dimensions: [0.015, 0.37, 0.186]
        - type: box
          dimensions: [0.015, 0.37, 0.186]
        - type: box
          dimensions: [0.359, 0.015, 0.186]
        - type: box
          dimensions: [0.359, 0.015, 0.186]
      primitive_poses:
        - position: {x: 0.455, y: -0.327, z: -0.119}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.269, y: -0.327, z: -0.018}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.642, y: -0.327, z: -0.018}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.455, y: -0.505, z: -0.018}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.455, y: -0.149, z: -0.018}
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
          dimensions: [0.065, 0.047, 0.059]
      primitive_poses:
        - position: {x: 0.391, y: -0.354, z: -0.082}
          orientation: {x: 0.0, y: 0.0, z: -0.581442027119287, w: 0.8135878373595652}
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
          dimensions: [0.042, 0.04, 0.055]
      primitive_poses:
        - position: {x: 0.512, y: -0.418, z: -0.084}
          orientation: {x: 0.0, y: 0.0, z: -0.0019999986666669333, w: 0.9999980000006666}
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
          dimensions: [0.044, 0.083, 0.054]
      primitive_poses:
        - position: {x: 0.391, y: -0.428, z: -0.085}
          orientation: {x: 0.0, y: 0.0, z: 0.31930878585700095, w: 0.9476507264148157}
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
          dimensions: [0.069, 0.067, 0.041]
      primitive_poses:
        - position: {x: 0.427, y: -0.217, z: -0.091}
          orientation: {x: 0.0, y: 0.0, z: 0.3400781505051082, w: 0.9403971775526684}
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
          dimensions: [0.06, 0.06, 0.653]
      primitive_poses:
        - position: {x: 0.317, y: 0.445, z: 0.068}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.317, y: 0.445, z: -0.274}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
