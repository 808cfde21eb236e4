name: panda_bin_0049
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
          dimensions: [0.556, 0.415, 0.05]
      primitive_poses:
        - position: {x: 0.525, y: 0.329, z: -0.214}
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
          dimensions: [0.486, 0.345, 0.015]
        - type: box
          dimensions: [0.015, 0.345, 0.188]
        - type: box
          dimensions: [0.015, 0.345, 0.188]
        - type: box
          dimensions: [0.456, 0.015, 0.188]
        - type: box
          dimensions: [0.456, 0.015, 0.188]
      primitive_poses:
        - position: {x: 0.525, y: 0.329, z: -0.182}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.29, y: 0.329, z: -0.08}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.761, y: 0.329, z: -0.08}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.525, y: 0.164, z: -0.08}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.525, y: 0.494, z: -0.08}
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
          dimensions: [0.083, 0.068, 0.04]
      primitive_poses:
        - position: {x: 0.686, y: 0.422, z: -0.154}
          orientation: {x: 0.0, y: 0.0, z: 0.25369661925756887, w: 0.9672838390965085}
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
          dimensions: [0.063, 0.067, 0.066]
      primitive_poses:
        - position: {x: 0.568, y: 0.27, z: -0.141}
          orientation: {x: 0.0, y: 0.0, z: 0.6182388132717445, w: 0.785990311495215}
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
          dimensions: [0.074, 0.084, 0.064]
      primitive_poses:
        - position: {x: 0.408, y: 0.418, z: -0.142}
          orientation: {x: 0.0, y: 0.0, z: 0.17656940728882045, w: 0.9842881917455246}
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
          dimensions: [0.044, 0.068, 0.052]
      primitive_poses:
        - position: {x: 0.576, y: 0.262, z: -0.148}
          orientation: {x: 0.0, y: 0.0, z: 0.6315106716243546, w: 0.7753671850320702}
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
          dimensions: [0.075, 0.069, 0.056]
      primitive_poses:
        - position: {x: 0.52, y: 0.23, z: -0.146}
          orientation: {x: 0.0, y: 0.0, z: 0.10281797541510752, w: 0.9947001879619498}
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
          dimensions: [0.06, 0.06, 0.609]
      primitive_poses:
        - position: {x: 0.433, y: -0.34, z: 0.024}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.433, y: -0.34, z: -0.295}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
