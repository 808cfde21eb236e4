name: mm_deep_shelf_0073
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
          dimensions: [0.72, 1.778, 0.03]
        - type: box
          dimensions: [0.72, 1.778, 0.03]
        - type: box
          dimensions: [0.72, 1.778, 0.03]
        - type: box
          dimensions: [0.72, 1.778, 0.03]
        - type: box
          dimensions: [0.72, 0.03, 1.671]
        - type: box
          dimensions: [0.72, 0.03, 1.671]
        - type: box
          dimensions: [0.03, 1.838, 1.671]
        - type: box
          dimensions: [0.72, 0.03, 1.135]
      primitive_poses:
        - position: {x: 2.046, y: -0.915, z: 0.491}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.046, y: -0.915, z: 0.879}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.046, y: -0.915, z: 1.268}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.046, y: -0.915, z: 1.656}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.046, y: -1.819, z: 0.836}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.046, y: -0.011, z: 0.836}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.421, y: -0.915, z: 0.836}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.046, y: -0.915, z: 1.074}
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
          dimensions: [0.084, 0.1, 0.093]
      primitive_poses:
        - position: {x: 2.279, y: -1.021, z: 0.552}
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
          dimensions: [0.126, 0.153, 0.168]
      primitive_poses:
        - position: {x: 2.302, y: -0.761, z: 0.59}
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
          dimensions: [0.153, 0.138, 0.082]
      primitive_poses:
        - position: {x: 2.296, y: -1.147, z: 0.935}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: shelf_item_3
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.123, 0.163, 0.097]
      primitive_poses:
        - position: {x: 2.307, y: -0.591, z: 1.332}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
