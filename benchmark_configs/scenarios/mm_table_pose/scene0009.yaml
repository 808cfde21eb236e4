name: mm_table_0009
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
          dimensions: [1.451, 0.943, 0.04]
        - type: box
          dimensions: [0.05, 0.05, 0.726]
        - type: box
          dimensions: [0.05, 0.05, 0.726]
        - type: box
          dimensions: [0.05, 0.05, 0.726]
        - type: box
          dimensions: [0.05, 0.05, 0.726]
      primitive_poses:
        - position: {x: 0.1, y: -0.094, z: 0.746}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.575, y: -0.516, z: 0.363}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.776, y: -0.516, z: 0.363}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.575, y: 0.327, z: 0.363}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.776, y: 0.327, z: 0.363}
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
          dimensions: [0.109, 0.039]
      primitive_poses:
        - position: {x: 0.085, y: -0.443, z: 0.821}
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
          dimensions: [0.245, 0.04]
      primitive_poses:
        - position: {x: -0.215, y: 0.238, z: 0.889}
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
        - type: cylinder
          dimensions: [0.223, 0.032]
      primitive_poses:
        - position: {x: -0.066, y: -0.413, z: 0.878}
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
          dimensions: [0.117, 0.074, 0.184]
      primitive_poses:
        - position: {x: -0.201, y: -0.228, z: 0.858}
          orientation: {x: 0.0, y: 0.0, z: -0.5205542864488859, w: 0.8538285746329243}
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
          dimensions: [0.176, 0.046]
      primitive_poses:
        - position: {x: -0.25, y: 0.089, z: 0.854}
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
          dimensions: [0.206, 0.041]
      primitive_poses:
        - position: {x: 0.431, y: -0.083, z: 0.869}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
