name: mm_table_0074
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
          dimensions: [1.473, 0.904, 0.04]
        - type: box
          dimensions: [0.05, 0.05, 0.755]
        - type: box
          dimensions: [0.05, 0.05, 0.755]
        - type: box
          dimensions: [0.05, 0.05, 0.755]
        - type: box
          dimensions: [0.05, 0.05, 0.755]
      primitive_poses:
        - position: {x: 0.055, y: 0.05, z: 0.775}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.632, y: -0.352, z: 0.377}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.742, y: -0.352, z: 0.377}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.632, y: 0.452, z: 0.377}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.742, y: 0.452, z: 0.377}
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
          dimensions: [0.124, 0.03]
      primitive_poses:
        - position: {x: 0.704, y: 0.404, z: 0.857}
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
          dimensions: [0.08, 0.09, 0.181]
      primitive_poses:
        - position: {x: 0.505, y: 0.306, z: 0.885}
          orientation: {x: 0.0, y: 0.0, z: 0.4595602474852446, w: 0.8881465976578984}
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
          dimensions: [0.157, 0.042]
      primitive_poses:
        - position: {x: -0.021, y: 0.393, z: 0.874}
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
          dimensions: [0.186, 0.04]
      primitive_poses:
        - position: {x: 0.265, y: 0.059, z: 0.888}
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
        - type: box
          dimensions: [0.096, 0.098, 0.198]
      primitive_poses:
        - position: {x: 0.31, y: 0.402, z: 0.894}
          orientation: {x: 0.0, y: 0.0, z: -0.5987984374182153, w: 0.8008997636068472}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
