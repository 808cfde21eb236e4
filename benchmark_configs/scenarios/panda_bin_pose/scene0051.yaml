name: panda_bin_0051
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
          dimensions: [0.463, 0.5, 0.05]
      primitive_poses:
        - position: {x: 0.491, y: -0.104, z: -0.034}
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
          dimensions: [0.393, 0.43, 0.015]
        - type: box
          dimensions: [0.015, 0.43, 0.286]
        - type: box
          dimensions: [0.015, 0.43, 0.286]
        - type: box
          dimensions: [0.363, 0.015, 0.286]
        - type: box
          dimensions: [0.363, 0.015, 0.286]
      primitive_poses:
        - position: {x: 0.491, y: -0.104, z: -0.002}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.302, y: -0.104, z: 0.149}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.68, y: -0.104, z: 0.149}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.491, y: -0.311, z: 0.149}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.491, y: 0.104, z: 0.149}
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
          dimensions: [0.043, 0.056, 0.068]
      primitive_poses:
        - position: {x: 0.589, y: -0.006, z: 0.04}
          orientation: {x: 0.0, y: 0.0, z: -0.0679476067814459, w: 0.9976888907533621}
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
          dimensions: [0.082, 0.086, 0.066]
      primitive_poses:
        - position: {x: 0.366, y: -0.222, z: 0.039}
          orientation: {x: 0.0, y: 0.0, z: -0.19915933922989795, w: 0.9799671206716634}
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
          dimensions: [0.045, 0.057, 0.062]
      primitive_poses:
        - position: {x: 0.612, y: -0.05, z: 0.037}
          orientation: {x: 0.0, y: 0.0, z: -0.46133562037617654, w: 0.8872257014830716}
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
          dimensions: [0.065, 0.066, 0.037]
      primitive_poses:
        - position: {x: 0.459, y: -0.159, z: 0.024}
          orientation: {x: 0.0, y: 0.0, z: -0.061960286300408236, w: 0.9980786156017829}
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
          dimensions: [0.06, 0.06, 0.623]
      primitive_poses:
        - position: {x: 0.466, y: 0.346, z: 0.038}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.466, y: 0.346, z: -0.288}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
