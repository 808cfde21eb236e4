name: mm_deep_shelf_0060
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
          dimensions: [0.783, 1.231, 0.03]
        - type: box
          dimensions: [0.783, 1.231, 0.03]
        - type: box
          dimensions: [0.783, 1.231, 0.03]
        - type: box
          dimensions: [0.783, 0.03, 1.252]
        - type: box
          dimensions: [0.783, 0.03, 1.252]
        - type: box
          dimensions: [0.03, 1.291, 1.252]
        - type: box
          dimensions: [0.783, 0.03, 0.81]
      primitive_poses:
        - position: {x: 2.409, y: 0.366, z: 0.397}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.409, y: 0.366, z: 0.817}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.409, y: 0.366, z: 1.237}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.409, y: -0.264, z: 0.626}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.409, y: 0.997, z: 0.626}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.815, y: 0.366, z: 0.626}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.409, y: 0.366, z: 0.817}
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
          dimensions: [0.166, 0.167, 0.204]
      primitive_poses:
        - position: {x: 2.681, y: 0.055, z: 0.513}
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
          dimensions: [0.176, 0.164, 0.147]
      primitive_poses:
        - position: {x: 2.679, y: 0.221, z: 0.905}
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
          dimensions: [0.156, 0.082, 0.167]
      primitive_poses:
        - position: {x: 2.675, y: 0.907, z: 0.915}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
