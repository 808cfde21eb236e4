name: panda_bin_0091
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
          dimensions: [0.547, 0.465, 0.05]
      primitive_poses:
        - position: {x: 0.482, y: 0.158, z: -0.082}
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
          dimensions: [0.477, 0.395, 0.015]
        - type: box
          dimensions: [0.015, 0.395, 0.242]
        - type: box
          dimensions: [0.015, 0.395, 0.242]
        - type: box
          dimensions: [0.447, 0.015, 0.242]
        - type: box
          dimensions: [0.447, 0.015, 0.242]
      primitive_poses:
        - position: {x: 0.482, y: 0.158, z: -0.049}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.251, y: 0.158, z: 0.079}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.713, y: 0.158, z: 0.079}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.482, y: -0.032, z: 0.079}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.482, y: 0.348, z: 0.079}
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
          dimensions: [0.044, 0.072, 0.056]
      primitive_poses:
        - position: {x: 0.329, y: 0.164, z: -0.014}
          orientation: {x: 0.0, y: 0.0, z: -0.03399344971195145, w: 0.9994220556785212}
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
          dimensions: [0.077, 0.05, 0.046]
      primitive_poses:
        - position: {x: 0.643, y: 0.119, z: -0.019}
          orientation: {x: 0.0, y: 0.0, z: 0.5290664023937387, w: 0.8485804274540785}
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
          dimensions: [0.084, 0.078, 0.032]
      primitive_poses:
        - position: {x: 0.364, y: 0.111, z: -0.026}
          orientation: {x: 0.0, y: 0.0, z: -0.3264071191561018, w: 0.9452292804204778}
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
          dimensions: [0.09, 0.056, 0.058]
      primitive_poses:
        - position: {x: 0.643, y: 0.254, z: -0.013}
          orientation: {x: 0.0, y: 0.0, z: -0.03199453894628012, w: 0.9994880436891754}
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
          dimensions: [0.063, 0.075, 0.044]
      primitive_poses:
        - position: {x: 0.527, y: 0.227, z: -0.02}
          orientation: {x: 0.0, y: 0.0, z: -0.6907313803714157, w: 0.7231114438108407}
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
          dimensions: [0.06, 0.06, 0.592]
      primitive_poses:
        - position: {x: 0.303, y: -0.363, z: 0.007}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.303, y: -0.363, z: -0.304}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
