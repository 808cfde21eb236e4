name: mm_deep_shelf_0094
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
          dimensions: [0.707, 1.356, 0.03]
        - type: box
          dimensions: [0.707, 1.356, 0.03]
        - type: box
          dimensions: [0.707, 1.356, 0.03]
        - type: box
          dimensions: [0.707, 0.03, 1.162]
        - type: box
          dimensions: [0.707, 0.03, 1.162]
        - type: box
          dimensions: [0.03, 1.416, 1.162]
      primitive_poses:
        - position: {x: 2.106, y: 0.035, z: 0.353}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.106, y: 0.035, z: 0.75}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.106, y: 0.035, z: 1.147}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.106, y: -0.658, z: 0.581}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.106, y: 0.728, z: 0.581}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.474, y: 0.035, z: 0.581}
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
          dimensions: [0.119, 0.086, 0.124]
      primitive_poses:
        - position: {x: 2.374, y: 0.106, z: 0.827}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
