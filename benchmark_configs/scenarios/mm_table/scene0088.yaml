name: mm_table_0088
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
          dimensions: [1.629, 0.811, 0.04]
        - type: box
          dimensions: [0.05, 0.05, 0.739]
        - type: box
          dimensions: [0.05, 0.05, 0.739]
        - type: box
          dimensions: [0.05, 0.05, 0.739]
        - type: box
          dimensions: [0.05, 0.05, 0.739]
      primitive_poses:
        - position: {x: 0.098, y: 0.286, z: 0.759}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.667, y: -0.069, z: 0.369}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.862, y: -0.069, z: 0.369}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.667, y: 0.642, z: 0.369}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.862, y: 0.642, z: 0.369}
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
          dimensions: [0.073, 0.097, 0.111]
      primitive_poses:
        - position: {x: 0.643, y: 0.584, z: 0.834}
          orientation: {x: 0.0, y: 0.0, z: -0.11375323640157597, w: 0.9935090342861342}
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
          dimensions: [0.087, 0.111, 0.123]
      primitive_poses:
        - position: {x: -0.12, y: 0.399, z: 0.84}
          orientation: {x: 0.0, y: 0.0, z: -0.35508033430172914, w: 0.9348357910307951}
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
          dimensions: [0.067, 0.03]
      primitive_poses:
        - position: {x: -0.504, y: 0.237, z: 0.813}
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
          dimensions: [0.086, 0.099, 0.18]
      primitive_poses:
        - position: {x: -0.023, y: 0.08, z: 0.869}
          orientation: {x: 0.0, y: 0.0, z: -0.6384633060733498, w: 0.7696522635566585}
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
          dimensions: [0.067, 0.119, 0.15]
      primitive_poses:
        - position: {x: 0.247, y: 0.524, z: 0.853}
          orientation: {x: 0.0, y: 0.0, z: 0.008499897646203087, w: 0.9999638752175021}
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
          dimensions: [0.142, 0.034]
      primitive_poses:
        - position: {x: 0.226, y: 0.087, z: 0.85}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
