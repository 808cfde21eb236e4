name: mm_deep_shelf_0033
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
          dimensions: [0.778, 1.421, 0.03]
        - type: box
          dimensions: [0.778, 1.421, 0.03]
        - type: box
          dimensions: [0.778, 1.421, 0.03]
        - type: box
          dimensions: [0.778, 1.421, 0.03]
        - type: box
          dimensions: [0.778, 0.03, 1.774]
        - type: box
          dimensions: [0.778, 0.03, 1.774]
        - type: box
          dimensions: [0.03, 1.481, 1.774]
      primitive_poses:
        - position: {x: 2.581, y: -0.932, z: 0.545}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.581, y: -0.932, z: 0.95}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.581, y: -0.932, z: 1.354}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.581, y: -0.932, z: 1.759}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.581, y: -1.658, z: 0.887}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.581, y: -0.207, z: 0.887}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.985, y: -0.932, z: 0.887}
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
          dimensions: [0.137, 0.155, 0.142]
      primitive_poses:
        - position: {x: 2.899, y: -1.095, z: 0.631}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
