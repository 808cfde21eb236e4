name: mm_deep_shelf_0067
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
          dimensions: [0.693, 1.792, 0.03]
        - type: box
          dimensions: [0.693, 1.792, 0.03]
        - type: box
          dimensions: [0.693, 1.792, 0.03]
        - type: box
          dimensions: [0.693, 1.792, 0.03]
        - type: box
          dimensions: [0.693, 0.03, 1.642]
        - type: box
          dimensions: [0.693, 0.03, 1.642]
        - type: box
          dimensions: [0.03, 1.852, 1.642]
      primitive_poses:
        - position: {x: 2.363, y: -0.191, z: 0.345}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.363, y: -0.191, z: 0.772}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.363, y: -0.191, z: 1.2}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.363, y: -0.191, z: 1.627}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.363, y: -1.102, z: 0.821}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.363, y: 0.72, z: 0.821}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.725, y: -0.191, z: 0.821}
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
          dimensions: [0.146, 0.137, 0.142]
      primitive_poses:
        - position: {x: 2.611, y: 0.143, z: 0.431}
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
          dimensions: [0.167, 0.114, 0.188]
      primitive_poses:
        - position: {x: 2.592, y: -0.142, z: 0.882}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
