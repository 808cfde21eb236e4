name: panda_bin_0095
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
          dimensions: [0.578, 0.548, 0.05]
      primitive_poses:
        - position: {x: 0.566, y: 0.208, z: -0.159}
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
          dimensions: [0.508, 0.478, 0.015]
        - type: box
          dimensions: [0.015, 0.478, 0.278]
        - type: box
          dimensions: [0.015, 0.478, 0.278]
        - type: box
          dimensions: [0.478, 0.015, 0.278]
        - type: box
          dimensions: [0.478, 0.015, 0.278]
      primitive_poses:
        - position: {x: 0.566, y: 0.208, z: -0.127}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.319, y: 0.208, z: 0.02}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.812, y: 0.208, z: 0.02}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.566, y: -0.024, z: 0.02}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.566, y: 0.439, z: 0.02}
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
          dimensions: [0.081, 0.065, 0.044]
      primitive_poses:
        - position: {x: 0.726, y: 0.244, z: -0.097}
          orientation: {x: 0.0, y: 0.0, z: -0.07542829229481046, w: 0.9971512286115325}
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
          dimensions: [0.086, 0.082, 0.054]
      primitive_poses:
        - position: {x: 0.41, y: 0.073, z: -0.092}
          orientation: {x: 0.0, y: 0.0, z: -0.1681966798731831, w: 0.9857534564380882}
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
          dimensions: [0.063, 0.057, 0.056]
      primitive_poses:
        - position: {x: 0.594, y: 0.251, z: -0.091}
          orientation: {x: 0.0, y: 0.0, z: 0.08091145555199805, w: 0.9967212932211577}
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
          dimensions: [0.059, 0.072, 0.051]
      primitive_poses:
        - position: {x: 0.48, y: 0.051, z: -0.094}
          orientation: {x: 0.0, y: 0.0, z: 0.6713286509741178, w: 0.7411597954431091}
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
          dimensions: [0.062, 0.073, 0.067]
      primitive_poses:
        - position: {x: 0.731, y: 0.162, z: -0.086}
          orientation: {x: 0.0, y: 0.0, z: 0.16622483788139697, w: 0.9860878780673167}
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
          dimensions: [0.06, 0.06, 0.631]
      primitive_poses:
        - position: {x: 0.477, y: -0.35, z: 0.046}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.477, y: -0.35, z: -0.284}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
