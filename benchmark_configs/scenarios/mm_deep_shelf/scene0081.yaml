name: mm_deep_shelf_0081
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
          dimensions: [0.645, 1.749, 0.03]
        - type: box
          dimensions: [0.645, 1.749, 0.03]
        - type: box
          dimensions: [0.645, 1.749, 0.03]
        - type: box
          dimensions: [0.645, 1.749, 0.03]
        - type: box
          dimensions: [0.645, 0.03, 1.932]
        - type: box
          dimensions: [0.645, 0.03, 1.932]
        - type: box
          dimensions: [0.03, 1.809, 1.932]
      primitive_poses:
        - position: {x: 2.244, y: -0.016, z: 0.577}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.244, y: -0.016, z: 1.024}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.244, y: -0.016, z: 1.471}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.244, y: -0.016, z: 1.917}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.244, y: -0.906, z: 0.966}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.244, y: 0.873, z: 0.966}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.582, y: -0.016, z: 0.966}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
