name: mm_deep_shelf_0052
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
          dimensions: [0.713, 1.356, 0.03]
        - type: box
          dimensions: [0.713, 1.356, 0.03]
        - type: box
          dimensions: [0.713, 1.356, 0.03]
        - type: box
          dimensions: [0.713, 0.03, 1.318]
        - type: box
          dimensions: [0.713, 0.03, 1.318]
        - type: box
          dimensions: [0.03, 1.416, 1.318]
      primitive_poses:
        - position: {x: 2.693, y: 0.436, z: 0.414}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.693, y: 0.436, z: 0.858}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.693, y: 0.436, z: 1.303}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.693, y: -0.257, z: 0.659}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.693, y: 1.13, z: 0.659}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 3.064, y: 0.436, z: 0.659}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
