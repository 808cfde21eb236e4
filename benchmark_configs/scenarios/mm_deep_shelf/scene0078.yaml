name: mm_deep_shelf_0078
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
          dimensions: [0.744, 1.62, 0.03]
        - type: box
          dimensions: [0.744, 1.62, 0.03]
        - type: box
          dimensions: [0.744, 1.62, 0.03]
        - type: box
          dimensions: [0.744, 0.03, 1.497]
        - type: box
          dimensions: [0.744, 0.03, 1.497]
        - type: box
          dimensions: [0.03, 1.68, 1.497]
        - type: box
          dimensions: [0.744, 0.03, 0.867]
      primitive_poses:
        - position: {x: 2.451, y: 0.747, z: 0.585}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.451, y: 0.747, z: 1.034}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.451, y: 0.747, z: 1.482}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.451, y: -0.078, z: 0.749}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.451, y: 1.572, z: 0.749}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.838, y: 0.747, z: 0.749}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.451, y: 0.747, z: 1.034}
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
          dimensions: [0.125, 0.111, 0.165]
      primitive_poses:
        - position: {x: 2.734, y: 1.274, z: 0.683}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
