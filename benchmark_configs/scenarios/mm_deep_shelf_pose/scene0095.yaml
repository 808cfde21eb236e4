name: mm_deep_shelf_0095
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
          dimensions: [0.786, 1.34, 0.03]
        - type: box
          dimensions: [0.786, 1.34, 0.03]
        - type: box
          dimensions: [0.786, 1.34, 0.03]
        - type: box
          dimensions: [0.786, 1.34, 0.03]
        - type: box
          dimensions: [0.786, 0.03, 1.734]
        - type: box
          dimensions: [0.786, 0.03, 1.734]
        - type: box
          dimensions: [0.03, 1.4, 1.734]
      primitive_poses:
        - position: {x: 2.1, y: -0.628, z: 0.504}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.1, y: -0.628, z: 0.909}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.1, y: -0.628, z: 1.314}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.1, y: -0.628, z: 1.719}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.1, y: -1.313, z: 0.867}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.1, y: 0.056, z: 0.867}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.508, y: -0.628, z: 0.867}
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
          dimensions: [0.092, 0.097, 0.109]
      primitive_poses:
        - position: {x: 2.409, y: -0.47, z: 1.384}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
