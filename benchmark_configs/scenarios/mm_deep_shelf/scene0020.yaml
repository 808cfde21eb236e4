name: mm_deep_shelf_0020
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
          dimensions: [0.637, 1.385, 0.03]
        - type: box
          dimensions: [0.637, 1.385, 0.03]
        - type: box
          dimensions: [0.637, 1.385, 0.03]
        - type: box
          dimensions: [0.637, 1.385, 0.03]
        - type: box
          dimensions: [0.637, 0.03, 1.749]
        - type: box
          dimensions: [0.637, 0.03, 1.749]
        - type: box
          dimensions: [0.03, 1.445, 1.749]
        - type: box
          dimensions: [0.637, 0.03, 1.317]
      primitive_poses:
        - position: {x: 2.438, y: 0.306, z: 0.388}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.438, y: 0.306, z: 0.836}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.438, y: 0.306, z: 1.285}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.438, y: 0.306, z: 1.734}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.438, y: -0.402, z: 0.875}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.438, y: 1.013, z: 0.875}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.771, y: 0.306, z: 0.875}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.438, y: 0.306, z: 1.061}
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
          dimensions: [0.134, 0.124, 0.163]
      primitive_poses:
        - position: {x: 2.673, y: 0.823, z: 0.933}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: shelf_item_1
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.088, 0.135, 0.206]
      primitive_poses:
        - position: {x: 2.632, y: 0.072, z: 1.404}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: shelf_item_2
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.157, 0.163, 0.093]
      primitive_poses:
        - position: {x: 2.632, y: 0.455, z: 1.347}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
