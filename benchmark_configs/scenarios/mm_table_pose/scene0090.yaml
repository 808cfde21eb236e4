name: mm_table_0090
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
          dimensions: [1.319, 0.971, 0.04]
        - type: box
          dimensions: [0.05, 0.05, 0.68]
        - type: box
          dimensions: [0.05, 0.05, 0.68]
        - type: box
          dimensions: [0.05, 0.05, 0.68]
        - type: box
          dimensions: [0.05, 0.05, 0.68]
      primitive_poses:
        - position: {x: -0.122, y: -0.149, z: 0.7}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.731, y: -0.585, z: 0.34}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.488, y: -0.585, z: 0.34}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.731, y: 0.287, z: 0.34}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.488, y: 0.287, z: 0.34}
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
        - type: cylinder
          dimensions: [0.226, 0.027]
      primitive_poses:
        - position: {x: -0.658, y: -0.295, z: 0.833}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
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
          dimensions: [0.091, 0.094, 0.132]
      primitive_poses:
        - position: {x: -0.119, y: 0.241, z: 0.786}
          orientation: {x: 0.0, y: 0.0, z: -0.5303386773580023, w: 0.8477858734952858}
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
          dimensions: [0.145, 0.028]
      primitive_poses:
        - position: {x: -0.101, y: -0.089, z: 0.793}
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
          dimensions: [0.103, 0.067, 0.178]
      primitive_poses:
        - position: {x: -0.629, y: 0.051, z: 0.809}
          orientation: {x: 0.0, y: 0.0, z: -0.49731398530548, w: 0.8675706311416845}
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
        - type: box
          dimensions: [0.094, 0.104, 0.083]
      primitive_poses:
        - position: {x: 0.148, y: -0.532, z: 0.761}
          orientation: {x: 0.0, y: 0.0, z: 0.641153172912237, w: 0.7674129324324495}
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
          dimensions: [0.169, 0.035]
      primitive_poses:
        - position: {x: -0.378, y: 0.173, z: 0.805}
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
          dimensions: [0.111, 0.089, 0.087]
      primitive_poses:
        - position: {x: 0.232, y: -0.094, z: 0.763}
          orientation: {x: 0.0, y: 0.0, z: 0.6653779534537484, w: 0.7465066503774106}
      meshes:
        []
      mesh_poses:
        []
    - id: clutter_7
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.051, 0.056, 0.115]
      primitive_poses:
        - position: {x: -0.261, y: 0.019, z: 0.777}
          orientation: {x: 0.0, y: 0.0, z: 0.4537776270755451, w: 0.891114956201324}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
