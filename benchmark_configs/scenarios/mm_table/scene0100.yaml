name: mm_table_0100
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
          dimensions: [1.779, 0.778, 0.04]
        - type: box
          dimensions: [0.05, 0.05, 0.672]
        - type: box
          dimensions: [0.05, 0.05, 0.672]
        - type: box
          dimensions: [0.05, 0.05, 0.672]
        - type: box
          dimensions: [0.05, 0.05, 0.672]
      primitive_poses:
        - position: {x: 0.219, y: 0.028, z: 0.692}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.62, y: -0.311, z: 0.336}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 1.059, y: -0.311, z: 0.336}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.62, y: 0.367, z: 0.336}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 1.059, y: 0.367, z: 0.336}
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
          dimensions: [0.063, 0.088, 0.168]
      primitive_poses:
        - position: {x: 0.859, y: -0.023, z: 0.796}
          orientation: {x: 0.0, y: 0.0, z: 0.33819667724779123, w: 0.941075452606513}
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
          dimensions: [0.083, 0.101, 0.142]
      primitive_poses:
        - position: {x: 0.202, y: 0.006, z: 0.783}
          orientation: {x: 0.0, y: 0.0, z: 0.12665887804737275, w: 0.9919463335341185}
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
          dimensions: [0.062, 0.026]
      primitive_poses:
        - position: {x: -0.26, y: -0.112, z: 0.743}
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
        - type: cylinder
          dimensions: [0.132, 0.026]
      primitive_poses:
        - position: {x: 0.801, y: 0.085, z: 0.778}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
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
          dimensions: [0.213, 0.037]
      primitive_poses:
        - position: {x: -0.323, y: -0.178, z: 0.819}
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
        - type: box
          dimensions: [0.103, 0.095, 0.069]
      primitive_poses:
        - position: {x: -0.214, y: -0.012, z: 0.746}
          orientation: {x: 0.0, y: 0.0, z: -0.32498890855922236, w: 0.9457178275328669}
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
          dimensions: [0.086, 0.098, 0.132]
      primitive_poses:
        - position: {x: 0.35, y: 0.272, z: 0.778}
          orientation: {x: 0.0, y: 0.0, z: 0.21920541125274792, w: 0.9756787317952123}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
