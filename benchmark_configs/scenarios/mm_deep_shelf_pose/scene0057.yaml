name: mm_deep_shelf_0057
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
          dimensions: [0.614, 1.39, 0.03]
        - type: box
          dimensions: [0.614, 1.39, 0.03]
        - type: box
          dimensions: [0.614, 1.39, 0.03]
        - type: box
          dimensions: [0.614, 1.39, 0.03]
        - type: box
          dimensions: [0.614, 0.03, 1.766]
        - type: box
          dimensions: [0.614, 0.03, 1.766]
        - type: box
          dimensions: [0.03, 1.45, 1.766]
      primitive_poses:
        - position: {x: 2.436, y: 0.935, z: 0.384}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.436, y: 0.935, z: 0.84}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.436, y: 0.935, z: 1.295}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.436, y: 0.935, z: 1.751}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.436, y: 0.225, z: 0.883}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.436, y: 1.645, z: 0.883}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.759, y: 0.935, z: 0.883}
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
          dimensions: [0.123, 0.122, 0.229]
      primitive_poses:
        - position: {x: 2.647, y: 1.477, z: 1.425}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
