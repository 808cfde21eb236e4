name: mm_deep_shelf_0072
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
          dimensions: [0.67, 1.668, 0.03]
        - type: box
          dimensions: [0.67, 1.668, 0.03]
        - type: box
          dimensions: [0.67, 1.668, 0.03]
        - type: box
          dimensions: [0.67, 0.03, 1.311]
        - type: box
          dimensions: [0.67, 0.03, 1.311]
        - type: box
          dimensions: [0.03, 1.728, 1.311]
        - type: box
          dimensions: [0.67, 0.03, 0.822]
      primitive_poses:
        - position: {x: 2.386, y: -0.934, z: 0.444}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.386, y: -0.934, z: 0.87}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.386, y: -0.934, z: 1.296}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.386, y: -1.783, z: 0.656}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.386, y: -0.085, z: 0.656}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.736, y: -0.934, z: 0.656}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.386, y: -0.934, z: 0.87}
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
          dimensions: [0.09, 0.113, 0.087]
      primitive_poses:
        - position: {x: 2.636, y: -0.408, z: 0.502}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
