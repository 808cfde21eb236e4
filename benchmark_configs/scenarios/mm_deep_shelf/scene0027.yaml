name: mm_deep_shelf_0027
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
          dimensions: [0.613, 1.456, 0.03]
        - type: box
          dimensions: [0.613, 1.456, 0.03]
        - type: box
          dimensions: [0.613, 1.456, 0.03]
        - type: box
          dimensions: [0.613, 1.456, 0.03]
        - type: box
          dimensions: [0.613, 0.03, 1.643]
        - type: box
          dimensions: [0.613, 0.03, 1.643]
        - type: box
          dimensions: [0.03, 1.516, 1.643]
        - type: box
          dimensions: [0.613, 0.03, 1.137]
      primitive_poses:
        - position: {x: 2.02, y: -0.536, z: 0.461}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.02, y: -0.536, z: 0.85}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.02, y: -0.536, z: 1.239}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.02, y: -0.536, z: 1.628}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.02, y: -1.279, z: 0.822}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.02, y: 0.207, z: 0.822}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.342, y: -0.536, z: 0.822}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.02, y: -0.536, z: 1.045}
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
          dimensions: [0.136, 0.086, 0.247]
      primitive_poses:
        - position: {x: 2.226, y: -1.018, z: 0.6}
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
          dimensions: [0.126, 0.15, 0.181]
      primitive_poses:
        - position: {x: 2.204, y: -1.083, z: 1.345}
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
          dimensions: [0.138, 0.175, 0.113]
      primitive_poses:
        - position: {x: 2.257, y: -0.138, z: 1.311}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
