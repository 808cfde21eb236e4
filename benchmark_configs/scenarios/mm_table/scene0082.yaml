name: mm_table_0082
fixed_frame_transforms:
  []
robot_state:
  joint_state:
    name: []
    position: []
world:
  collision_objects:
    - id: table
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [1.551, 0.883, 0.04]
        - type: box
          dimensions: [0.05, 0.05, 0.696]
        - type: box
          dimensions: [0.05, 0.05, 0.696]
        - type: box
          dimensions: [0.05, 0.05, 0.696]
        - type: box
          dimensions: [0.05, 0.05, 0.696]
      primitive_poses:
        - position: {x: -0.214, y: 0.06, z: 0.716}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.94, y: -0.332, z: 0.348}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.511, y: -0.332, z: 0.348}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.94, y: 0.452, z: 0.348}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.511, y: 0.452, z: 0.348}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: clutter_0
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.081, 0.096, 0.132]
      primitive_poses:
        - position: {x: 0.057, y: -0.096, z: 0.801}
          orientation: {x: 0.0, y: 0.0, z: -0.010499807063563566, w: 0.999944875506459}
      meshes:
        []
      mesh_poses:
        []
    - id: clutter_1
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.083, 0.08, 0.091]
      primitive_poses:
        - position: {x: -0.224, y: 0.391, z: 0.781}
          orientation: {x: 0.0, y: 0.0, z: 0.19180405339844533, w: 0.9814332402664617}
      meshes:
        []
      mesh_poses:
        []
    - id: clutter_2
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: cylinder
          dimensions: [0.2, 0.029]
      primitive_poses:
        - position: {x: 0.239, y: 0.013, z: 0.836}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: clutter_3
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.076, 0.107, 0.166]
      primitive_poses:
        - position: {x: -0.262, y: 0.061, z: 0.818}
          orientation: {x: 0.0, y: 0.0, z: 0.6295702822111382, w: 0.7769435370453813}
      meshes:
        []
      mesh_poses:
        []
    - id: clutter_4
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: cylinder
          dimensions: [0.221, 0.025]
      primitive_poses:
        - position: {x: -0.805, y: -0.277, z: 0.847}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: clutter_5
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: cylinder
          dimensions: [0.222, 0.045]
      primitive_poses:
        - position: {x: 0.142, y: 0.227, z: 0.847}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: clutter_6
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.114, 0.075, 0.19]
      primitive_poses:
        - position: {x: -0.842, y: -0.134, z: 0.83}
          orientation: {x: 0.0, y: 0.0, z: -0.0948571686345573, w: 0.9954908927552453}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
