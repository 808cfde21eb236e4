name: mm_table_0024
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
          dimensions: [1.376, 0.953, 0.04]
        - type: box
          dimensions: [0.05, 0.05, 0.726]
        - type: box
          dimensions: [0.05, 0.05, 0.726]
        - type: box
          dimensions: [0.05, 0.05, 0.726]
        - type: box
          dimensions: [0.05, 0.05, 0.726]
      primitive_poses:
        - position: {x: -0.272, y: -0.18, z: 0.746}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.91, y: -0.607, z: 0.363}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.366, y: -0.607, z: 0.363}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.91, y: 0.246, z: 0.363}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.366, y: 0.246, z: 0.363}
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
          dimensions: [0.082, 0.091, 0.065]
      primitive_poses:
        - position: {x: -0.178, y: -0.542, z: 0.798}
          orientation: {x: 0.0, y: 0.0, z: -0.0948571686345573, w: 0.9954908927552453}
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
          dimensions: [0.099, 0.068, 0.171]
      primitive_poses:
        - position: {x: -0.665, y: -0.353, z: 0.852}
          orientation: {x: 0.0, y: 0.0, z: 0.6438351856327738, w: 0.7651642005094147}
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
          dimensions: [0.068, 0.071, 0.12]
      primitive_poses:
        - position: {x: -0.364, y: -0.488, z: 0.826}
          orientation: {x: 0.0, y: 0.0, z: -0.6154840660891978, w: 0.7881493287380938}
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
          dimensions: [0.071, 0.032]
      primitive_poses:
        - position: {x: -0.456, y: -0.224, z: 0.802}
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
          dimensions: [0.165, 0.038]
      primitive_poses:
        - position: {x: -0.611, y: -0.399, z: 0.849}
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
          dimensions: [0.236, 0.042]
      primitive_poses:
        - position: {x: -0.739, y: 0.049, z: 0.884}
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
          dimensions: [0.059, 0.115, 0.06]
      primitive_poses:
        - position: {x: -0.321, y: -0.567, z: 0.796}
          orientation: {x: 0.0, y: 0.0, z: 0.17410813759359595, w: 0.9847265389049334}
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
          dimensions: [0.071, 0.099, 0.158]
      primitive_poses:
        - position: {x: -0.624, y: 0.136, z: 0.845}
          orientation: {x: 0.0, y: 0.0, z: 0.006499954229263357, w: 0.9999788750743775}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
