name: mm_table_0079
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
          dimensions: [1.307, 0.897, 0.04]
        - type: box
          dimensions: [0.05, 0.05, 0.706]
        - type: box
          dimensions: [0.05, 0.05, 0.706]
        - type: box
          dimensions: [0.05, 0.05, 0.706]
        - type: box
          dimensions: [0.05, 0.05, 0.706]
      primitive_poses:
        - position: {x: -0.078, y: 0.278, z: 0.726}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.682, y: -0.121, z: 0.353}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.526, y: -0.121, z: 0.353}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.682, y: 0.676, z: 0.353}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.526, y: 0.676, z: 0.353}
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
          dimensions: [0.217, 0.041]
      primitive_poses:
        - position: {x: -0.29, y: 0.027, z: 0.855}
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
        - type: cylinder
          dimensions: [0.106, 0.034]
      primitive_poses:
        - position: {x: 0.077, y: 0.333, z: 0.799}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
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
        - type: box
          dimensions: [0.07, 0.096, 0.191]
      primitive_poses:
        - position: {x: -0.205, y: -0.072, z: 0.842}
          orientation: {x: 0.0, y: 0.0, z: 0.4091296272260025, w: 0.9124762726372189}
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
          dimensions: [0.077, 0.12, 0.097]
      primitive_poses:
        - position: {x: -0.625, y: -0.012, z: 0.795}
          orientation: {x: 0.0, y: 0.0, z: -0.5867180279040328, w: 0.8097913038137682}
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
          dimensions: [0.248, 0.028]
      primitive_poses:
        - position: {x: -0.59, y: 0.518, z: 0.87}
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
          dimensions: [0.248, 0.029]
      primitive_poses:
        - position: {x: -0.424, y: 0.312, z: 0.87}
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
          dimensions: [0.082, 0.086, 0.169]
      primitive_poses:
        - position: {x: -0.554, y: 0.413, z: 0.831}
          orientation: {x: 0.0, y: 0.0, z: -0.2777969202809399, w: 0.9606398238062095}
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
          dimensions: [0.061, 0.051, 0.051]
      primitive_poses:
        - position: {x: -0.339, y: 0.245, z: 0.772}
          orientation: {x: 0.0, y: 0.0, z: 0.5732772124838971, w: 0.8193614816713639}
      meshes:
        []
      mesh_poses:
        []
    - id: clutter_8
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: cylinder
          dimensions: [0.219, 0.032]
      primitive_poses:
        - position: {x: -0.642, y: 0.017, z: 0.856}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
