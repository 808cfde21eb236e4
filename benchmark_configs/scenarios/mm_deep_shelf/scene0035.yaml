name: mm_deep_shelf_0035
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
          dimensions: [0.734, 1.369, 0.03]
        - type: box
          dimensions: [0.734, 1.369, 0.03]
        - type: box
          dimensions: [0.734, 1.369, 0.03]
        - type: box
          dimensions: [0.734, 1.369, 0.03]
        - type: box
          dimensions: [0.734, 0.03, 1.789]
        - type: box
          dimensions: [0.734, 0.03, 1.789]
        - type: box
          dimensions: [0.03, 1.429, 1.789]
      primitive_poses:
        - position: {x: 2.067, y: -0.28, z: 0.518}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.067, y: -0.28, z: 0.937}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.067, y: -0.28, z: 1.355}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.067, y: -0.28, z: 1.774}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.067, y: -0.979, z: 0.894}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.067, y: 0.419, z: 0.894}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.449, y: -0.28, z: 0.894}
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
          dimensions: [0.095, 0.11, 0.171]
      primitive_poses:
        - position: {x: 2.313, y: -0.81, z: 0.619}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
