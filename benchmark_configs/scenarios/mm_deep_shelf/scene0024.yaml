name: mm_deep_shelf_0024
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
          dimensions: [0.652, 1.46, 0.03]
        - type: box
          dimensions: [0.652, 1.46, 0.03]
        - type: box
          dimensions: [0.652, 1.46, 0.03]
        - type: box
          dimensions: [0.652, 1.46, 0.03]
        - type: box
          dimensions: [0.652, 0.03, 1.785]
        - type: box
          dimensions: [0.652, 0.03, 1.785]
        - type: box
          dimensions: [0.03, 1.52, 1.785]
      primitive_poses:
        - position: {x: 2.193, y: -0.885, z: 0.549}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.193, y: -0.885, z: 0.956}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.193, y: -0.885, z: 1.363}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.193, y: -0.885, z: 1.77}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.193, y: -1.63, z: 0.892}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.193, y: -0.14, z: 0.892}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.533, y: -0.885, z: 0.892}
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
          dimensions: [0.149, 0.118, 0.097]
      primitive_poses:
        - position: {x: 2.438, y: -1.439, z: 0.613}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
