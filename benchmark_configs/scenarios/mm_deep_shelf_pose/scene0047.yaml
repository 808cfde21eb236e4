name: mm_deep_shelf_0047
fixed_frame_transforms:
  []
robot_state:
  joint_state:
    name: []
    position: []
world:
  collision_objects:
    - id: shelf
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.782, 1.798, 0.03]
        - type: box
          dimensions: [0.782, 1.798, 0.03]
        - type: box
          dimensions: [0.782, 1.798, 0.03]
        - type: box
          dimensions: [0.782, 0.03, 1.2]
        - type: box
          dimensions: [0.782, 0.03, 1.2]
        - type: box
          dimensions: [0.03, 1.858, 1.2]
      primitive_poses:
        - position: {x: 2.287, y: -0.163, z: 0.363}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.287, y: -0.163, z: 0.774}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.287, y: -0.163, z: 1.185}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.287, y: -1.077, z: 0.6}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.287, y: 0.751, z: 0.6}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.693, y: -0.163, z: 0.6}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: shelf_item_0
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.122, 0.177, 0.169]
      primitive_poses:
        - position: {x: 2.566, y: -0.606, z: 0.874}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
