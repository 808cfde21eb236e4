name: panda_bin_0011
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
          dimensions: [0.575, 0.482, 0.05]
      primitive_poses:
        - position: {x: 0.55, y: 0.305, z: -0.221}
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
          dimensions: [0.505, 0.412, 0.015]
        - type: box
          dimensions: [0.015, 0.412, 0.291]
        - type: box
          dimensions: [0.015, 0.412, 0.291]
        - type: box
          dimensions: [0.475, 0.015, 0.291]
        - type: box
          dimensions: [0.475, 0.015, 0.291]
      primitive_poses:
        - position: {x: 0.55, y: 0.305, z: -0.188}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.304, y: 0.305, z: -0.036}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.795, y: 0.305, z: -0.036}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.55, y: 0.107, z: -0.036}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.55, y: 0.504, z: -0.036}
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
          dimensions: [0.083, 0.046, 0.065]
      primitive_poses:
        - position: {x: 0.473, y: 0.396, z: -0.149}
          orientation: {x: 0.0, y: 0.0, z: -0.4855568204913554, w: 0.8742051098422645}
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
          dimensions: [0.06, 0.058, 0.042]
      primitive_poses:
        - position: {x: 0.506, y: 0.414, z: -0.16}
          orientation: {x: 0.0, y: 0.0, z: -0.29121821483238935, w: 0.9566566528017438}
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
          dimensions: [0.046, 0.059, 0.042]
      primitive_poses:
        - position: {x: 0.642, y: 0.182, z: -0.16}
          orientation: {x: 0.0, y: 0.0, z: -0.6946980259753357, w: 0.7193015033391573}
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
          dimensions: [0.044, 0.079, 0.053]
      primitive_poses:
        - position: {x: 0.457, y: 0.297, z: -0.154}
          orientation: {x: 0.0, y: 0.0, z: -0.22018098021923352, w: 0.9754590385811684}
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
          dimensions: [0.048, 0.043, 0.036]
      primitive_poses:
        - position: {x: 0.527, y: 0.247, z: -0.163}
          orientation: {x: 0.0, y: 0.0, z: 0.4715079855697882, w: 0.8818617916339955}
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
          dimensions: [0.06, 0.06, 0.663]
      primitive_poses:
        - position: {x: 0.401, y: -0.364, z: 0.078}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.401, y: -0.364, z: -0.268}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
