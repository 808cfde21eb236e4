name: mm_deep_shelf_0007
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
          dimensions: [0.634, 1.349, 0.03]
        - type: box
          dimensions: [0.634, 1.349, 0.03]
        - type: box
          dimensions: [0.634, 1.349, 0.03]
        - type: box
          dimensions: [0.634, 0.03, 1.475]
        - type: box
          dimensions: [0.634, 0.03, 1.475]
        - type: box
          dimensions: [0.03, 1.409, 1.475]
        - type: box
          dimensions: [0.634, 0.03, 0.873]
      primitive_poses:
        - position: {x: 2.681, y: 0.532, z: 0.557}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.681, y: 0.532, z: 1.009}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.681, y: 0.532, z: 1.46}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.681, y: -0.157, z: 0.738}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.681, y: 1.221, z: 0.738}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 3.013, y: 0.532, z: 0.738}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.681, y: 0.532, z: 1.009}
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
          dimensions: [0.115, 0.113, 0.146]
      primitive_poses:
        - position: {x: 2.939, y: 0.146, z: 0.645}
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
          dimensions: [0.102, 0.172, 0.158]
      primitive_poses:
        - position: {x: 2.946, y: 0.239, z: 1.102}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
