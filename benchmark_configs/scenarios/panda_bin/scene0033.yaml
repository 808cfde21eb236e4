name: panda_bin_0033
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
          dimensions: [0.465, 0.486, 0.05]
      primitive_poses:
        - position: {x: 0.572, y: -0.318, z: -0.158}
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
          dimensions: [0.395, 0.416, 0.015]
        - type: box
          dimensions: [0.015, 0.416, 0.252]
        - type: box
          dimensions: [0.015, 0.416, 0.252]
        - type: box
          dimensions: [0.365, 0.015, 0.252]
        - type: box
          dimensions: [0.365, 0.015, 0.252]
      primitive_poses:
        - position: {x: 0.572, y: -0.318, z: -0.126}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.382, y: -0.318, z: 0.007}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.762, y: -0.318, z: 0.007}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.572, y: -0.519, z: 0.007}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.572, y: -0.117, z: 0.007}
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
          dimensions: [0.07, 0.04, 0.044]
      primitive_poses:
        - position: {x: 0.675, y: -0.196, z: -0.096}
          orientation: {x: 0.0, y: 0.0, z: -0.3898788241091714, w: 0.9208661697072218}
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
          dimensions: [0.046, 0.058, 0.032]
      primitive_poses:
        - position: {x: 0.692, y: -0.372, z: -0.102}
          orientation: {x: 0.0, y: 0.0, z: 0.037491211555460265, w: 0.9992969573935987}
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
          dimensions: [0.076, 0.048, 0.046]
      primitive_poses:
        - position: {x: 0.497, y: -0.213, z: -0.095}
          orientation: {x: 0.0, y: 0.0, z: 0.5773668368720173, w: 0.8164848655550214}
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
          dimensions: [0.051, 0.066, 0.043]
      primitive_poses:
        - position: {x: 0.563, y: -0.429, z: -0.097}
          orientation: {x: 0.0, y: 0.0, z: 0.6925369985634013, w: 0.7213823574366063}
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
          dimensions: [0.06, 0.06, 0.661]
      primitive_poses:
        - position: {x: 0.411, y: 0.376, z: 0.076}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.411, y: 0.376, z: -0.269}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
