name: panda_bin_0073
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
          dimensions: [0.531, 0.543, 0.05]
      primitive_poses:
        - position: {x: 0.538, y: 0.164, z: -0.137}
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
          dimensions: [0.461, 0.473, 0.015]
        - type: box
          dimensions: [0.015, 0.473, 0.226]
        - type: box
          dimensions: [0.015, 0.473, 0.226]
        - type: box
          dimensions: [0.431, 0.015, 0.226]
        - type: box
          dimensions: [0.431, 0.015, 0.226]
      primitive_poses:
        - position: {x: 0.538, y: 0.164, z: -0.104}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.315, y: 0.164, z: 0.016}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.761, y: 0.164, z: 0.016}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.538, y: -0.065, z: 0.016}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.538, y: 0.393, z: 0.016}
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
          dimensions: [0.081, 0.077, 0.05]
      primitive_poses:
        - position: {x: 0.458, y: 0.253, z: -0.072}
          orientation: {x: 0.0, y: 0.0, z: 0.034992854604336196, w: 0.9993875625234886}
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
          dimensions: [0.063, 0.065, 0.053]
      primitive_poses:
        - position: {x: 0.415, y: 0.252, z: -0.07}
          orientation: {x: 0.0, y: 0.0, z: 0.5387898780831218, w: 0.8424401861706116}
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
          dimensions: [0.082, 0.043, 0.034]
      primitive_poses:
        - position: {x: 0.471, y: 0.211, z: -0.08}
          orientation: {x: 0.0, y: 0.0, z: 0.14003820517882434, w: 0.9901461008812252}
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
          dimensions: [0.055, 0.072, 0.064]
      primitive_poses:
        - position: {x: 0.398, y: 0.231, z: -0.065}
          orientation: {x: 0.0, y: 0.0, z: 0.14251313023335946, w: 0.9897929115280072}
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
          dimensions: [0.074, 0.06, 0.035]
      primitive_poses:
        - position: {x: 0.523, y: 0.23, z: -0.079}
          orientation: {x: 0.0, y: 0.0, z: -0.6702161564532647, w: 0.7421659542373343}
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
          dimensions: [0.06, 0.06, 0.654]
      primitive_poses:
        - position: {x: 0.381, y: -0.33, z: 0.069}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.381, y: -0.33, z: -0.273}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
