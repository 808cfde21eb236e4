name: panda_bin_0009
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
          dimensions: [0.49, 0.442, 0.05]
      primitive_poses:
        - position: {x: 0.454, y: -0.232, z: -0.107}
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
          dimensions: [0.42, 0.372, 0.015]
        - type: box
          dimensions: [0.015, 0.372, 0.216]
        - type: box
          dimensions: [0.015, 0.372, 0.216]
        - type: box
          dimensions: [0.39, 0.015, 0.216]
        - type: box
          dimensions: [0.39, 0.015, 0.216]
      primitive_poses:
        - position: {x: 0.454, y: -0.232, z: -0.074}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.252, y: -0.232, z: 0.041}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.656, y: -0.232, z: 0.041}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.454, y: -0.41, z: 0.041}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.454, y: -0.053, z: 0.041}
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
          dimensions: [0.066, 0.047, 0.042]
      primitive_poses:
        - position: {x: 0.488, y: -0.229, z: -0.046}
          orientation: {x: 0.0, y: 0.0, z: -0.2897829027708758, w: 0.9570924037216496}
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
          dimensions: [0.054, 0.079, 0.058]
      primitive_poses:
        - position: {x: 0.417, y: -0.326, z: -0.038}
          orientation: {x: 0.0, y: 0.0, z: -0.29360894391665376, w: 0.9559256184725605}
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
          dimensions: [0.075, 0.073, 0.059]
      primitive_poses:
        - position: {x: 0.584, y: -0.154, z: -0.037}
          orientation: {x: 0.0, y: 0.0, z: 0.6950575898747684, w: 0.7189540644279565}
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
          dimensions: [0.048, 0.06, 0.038]
      primitive_poses:
        - position: {x: 0.318, y: -0.123, z: -0.048}
          orientation: {x: 0.0, y: 0.0, z: -0.4345152562081226, w: 0.9006644725547853}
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
          dimensions: [0.057, 0.055, 0.043]
      primitive_poses:
        - position: {x: 0.409, y: -0.154, z: -0.046}
          orientation: {x: 0.0, y: 0.0, z: 0.09883836273067999, w: 0.9951035011759926}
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
          dimensions: [0.06, 0.06, 0.76]
      primitive_poses:
        - position: {x: 0.345, y: 0.454, z: 0.175}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.345, y: 0.454, z: -0.22}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
