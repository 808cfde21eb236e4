name: panda_bin_0048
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
          dimensions: [0.451, 0.468, 0.05]
      primitive_poses:
        - position: {x: 0.547, y: -0.144, z: -0.063}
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
          dimensions: [0.381, 0.398, 0.015]
        - type: box
          dimensions: [0.015, 0.398, 0.199]
        - type: box
          dimensions: [0.015, 0.398, 0.199]
        - type: box
          dimensions: [0.351, 0.015, 0.199]
        - type: box
          dimensions: [0.351, 0.015, 0.199]
      primitive_poses:
        - position: {x: 0.547, y: -0.144, z: -0.03}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.364, y: -0.144, z: 0.077}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.73, y: -0.144, z: 0.077}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.547, y: -0.336, z: 0.077}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.547, y: 0.048, z: 0.077}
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
          dimensions: [0.067, 0.054, 0.044]
      primitive_poses:
        - position: {x: 0.642, y: -0.192, z: -0.001}
          orientation: {x: 0.0, y: 0.0, z: 0.3760224889996384, w: 0.9266105372628334}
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
          dimensions: [0.081, 0.067, 0.033]
      primitive_poses:
        - position: {x: 0.525, y: -0.017, z: -0.006}
          orientation: {x: 0.0, y: 0.0, z: 0.3746321506897417, w: 0.9271735283481612}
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
          dimensions: [0.042, 0.084, 0.031]
      primitive_poses:
        - position: {x: 0.584, y: -0.273, z: -0.007}
          orientation: {x: 0.0, y: 0.0, z: -0.5383685906588541, w: 0.8427094757934073}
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
          dimensions: [0.068, 0.04, 0.056]
      primitive_poses:
        - position: {x: 0.645, y: -0.029, z: 0.005}
          orientation: {x: 0.0, y: 0.0, z: 0.6620119479241982, w: 0.7494932826954547}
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
          dimensions: [0.062, 0.068, 0.065]
      primitive_poses:
        - position: {x: 0.508, y: -0.185, z: 0.01}
          orientation: {x: 0.0, y: 0.0, z: 0.0604630992331157, w: 0.9981704331581488}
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
          dimensions: [0.06, 0.06, 0.636]
      primitive_poses:
        - position: {x: 0.317, y: 0.479, z: 0.051}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.317, y: 0.479, z: -0.282}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
