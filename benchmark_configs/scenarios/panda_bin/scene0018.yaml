name: panda_bin_0018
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
          dimensions: [0.505, 0.442, 0.05]
      primitive_poses:
        - position: {x: 0.473, y: -0.208, z: -0.015}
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
          dimensions: [0.435, 0.372, 0.015]
        - type: box
          dimensions: [0.015, 0.372, 0.206]
        - type: box
          dimensions: [0.015, 0.372, 0.206]
        - type: box
          dimensions: [0.405, 0.015, 0.206]
        - type: box
          dimensions: [0.405, 0.015, 0.206]
      primitive_poses:
        - position: {x: 0.473, y: -0.208, z: 0.018}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.262, y: -0.208, z: 0.128}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.683, y: -0.208, z: 0.128}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.473, y: -0.387, z: 0.128}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.473, y: -0.03, z: 0.128}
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
          dimensions: [0.054, 0.087, 0.037]
      primitive_poses:
        - position: {x: 0.379, y: -0.165, z: 0.044}
          orientation: {x: 0.0, y: 0.0, z: -0.034992854604336196, w: 0.9993875625234886}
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
          dimensions: [0.073, 0.076, 0.063]
      primitive_poses:
        - position: {x: 0.459, y: -0.23, z: 0.057}
          orientation: {x: 0.0, y: 0.0, z: 0.03799085532693703, w: 0.9992780868764849}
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
          dimensions: [0.088, 0.045, 0.067]
      primitive_poses:
        - position: {x: 0.496, y: -0.252, z: 0.059}
          orientation: {x: 0.0, y: 0.0, z: 0.27347124297444314, w: 0.9618801792666346}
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
          dimensions: [0.075, 0.083, 0.051]
      primitive_poses:
        - position: {x: 0.496, y: -0.285, z: 0.051}
          orientation: {x: 0.0, y: 0.0, z: 0.5534493287659066, w: 0.8328828491982335}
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
          dimensions: [0.08, 0.063, 0.046]
      primitive_poses:
        - position: {x: 0.441, y: -0.172, z: 0.048}
          orientation: {x: 0.0, y: 0.0, z: 0.3221502968833604, w: 0.9466885370690631}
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
          dimensions: [0.06, 0.06, 0.59]
      primitive_poses:
        - position: {x: 0.363, y: 0.301, z: 0.005}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.363, y: 0.301, z: -0.305}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
