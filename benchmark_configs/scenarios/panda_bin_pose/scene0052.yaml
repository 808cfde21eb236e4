name: panda_bin_0052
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
          dimensions: [0.576, 0.487, 0.05]
      primitive_poses:
        - position: {x: 0.486, y: -0.184, z: -0.226}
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
          dimensions: [0.506, 0.417, 0.015]
        - type: box
          dimensions: [0.015, 0.417, 0.249]
        - type: box
          dimensions: [0.015, 0.417, 0.249]
        - type: box
          dimensions: [0.476, 0.015, 0.249]
        - type: box
          dimensions: [0.476, 0.015, 0.249]
      primitive_poses:
        - position: {x: 0.486, y: -0.184, z: -0.193}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.24, y: -0.184, z: -0.061}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.731, y: -0.184, z: -0.061}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.486, y: -0.385, z: -0.061}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.486, y: 0.017, z: -0.061}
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
          dimensions: [0.089, 0.073, 0.044]
      primitive_poses:
        - position: {x: 0.661, y: -0.315, z: -0.164}
          orientation: {x: 0.0, y: 0.0, z: -0.6099519865457456, w: 0.7924383724359255}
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
          dimensions: [0.072, 0.067, 0.047]
      primitive_poses:
        - position: {x: 0.661, y: -0.197, z: -0.162}
          orientation: {x: 0.0, y: 0.0, z: -0.6541059199871117, w: 0.7564029649848117}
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
          dimensions: [0.088, 0.089, 0.069]
      primitive_poses:
        - position: {x: 0.355, y: -0.196, z: -0.151}
          orientation: {x: 0.0, y: 0.0, z: 0.18984080461851086, w: 0.9818148852516937}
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
          dimensions: [0.077, 0.077, 0.052]
      primitive_poses:
        - position: {x: 0.389, y: -0.158, z: -0.16}
          orientation: {x: 0.0, y: 0.0, z: 0.6950575898747684, w: 0.7189540644279565}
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
          dimensions: [0.044, 0.062, 0.04]
      primitive_poses:
        - position: {x: 0.553, y: -0.282, z: -0.166}
          orientation: {x: 0.0, y: 0.0, z: 0.6841954908027259, w: 0.7292986564948664}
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
          dimensions: [0.06, 0.06, 0.77]
      primitive_poses:
        - position: {x: 0.375, y: 0.401, z: 0.185}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.375, y: 0.401, z: -0.215}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
