name: mm_deep_shelf_0071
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
          dimensions: [0.765, 1.461, 0.03]
        - type: box
          dimensions: [0.765, 1.461, 0.03]
        - type: box
          dimensions: [0.765, 1.461, 0.03]
        - type: box
          dimensions: [0.765, 1.461, 0.03]
        - type: box
          dimensions: [0.765, 0.03, 1.744]
        - type: box
          dimensions: [0.765, 0.03, 1.744]
        - type: box
          dimensions: [0.03, 1.521, 1.744]
      primitive_poses:
        - position: {x: 2.101, y: -0.944, z: 0.478}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.101, y: -0.944, z: 0.895}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.101, y: -0.944, z: 1.312}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.101, y: -0.944, z: 1.729}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.101, y: -1.69, z: 0.872}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.101, y: -0.199, z: 0.872}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.498, y: -0.944, z: 0.872}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
