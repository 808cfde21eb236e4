name: panda_bin_0061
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
          dimensions: [0.556, 0.493, 0.05]
      primitive_poses:
        - position: {x: 0.482, y: -0.34, z: -0.004}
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
          dimensions: [0.486, 0.423, 0.015]
        - type: box
          dimensions: [0.015, 0.423, 0.253]
        - type: box
          dimensions: [0.015, 0.423, 0.253]
        - type: box
          dimensions: [0.456, 0.015, 0.253]
        - type: box
          dimensions: [0.456, 0.015, 0.253]
      primitive_poses:
        - position: {x: 0.482, y: -0.34, z: 0.029}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.246, y: -0.34, z: 0.163}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.718, y: -0.34, z: 0.163}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.482, y: -0.544, z: 0.163}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.482, y: -0.136, z: 0.163}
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
          dimensions: [0.077, 0.053, 0.07]
      primitive_poses:
        - position: {x: 0.304, y: -0.232, z: 0.071}
          orientation: {x: 0.0, y: 0.0, z: -0.5226872289306592, w: 0.8525245220595057}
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
          dimensions: [0.074, 0.06, 0.033]
      primitive_poses:
        - position: {x: 0.541, y: -0.366, z: 0.053}
          orientation: {x: 0.0, y: 0.0, z: 0.08340300334125647, w: 0.9965159000405656}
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
          dimensions: [0.07, 0.075, 0.049]
      primitive_poses:
        - position: {x: 0.488, y: -0.31, z: 0.061}
          orientation: {x: 0.0, y: 0.0, z: 0.13112133906413045, w: 0.9913663270668565}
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
          dimensions: [0.047, 0.061, 0.068]
      primitive_poses:
        - position: {x: 0.382, y: -0.415, z: 0.07}
          orientation: {x: 0.0, y: 0.0, z: -0.5662920142398371, w: 0.8242046800450651}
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
        - position: {x: 0.391, y: 0.41, z: 0.069}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.391, y: 0.41, z: -0.273}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
