name: mm_deep_shelf_0051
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
          dimensions: [0.66, 1.799, 0.03]
        - type: box
          dimensions: [0.66, 1.799, 0.03]
        - type: box
          dimensions: [0.66, 1.799, 0.03]
        - type: box
          dimensions: [0.66, 0.03, 1.249]
        - type: box
          dimensions: [0.66, 0.03, 1.249]
        - type: box
          dimensions: [0.03, 1.859, 1.249]
      primitive_poses:
        - position: {x: 2.026, y: 0.289, z: 0.454}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.026, y: 0.289, z: 0.844}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.026, y: 0.289, z: 1.234}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.026, y: -0.626, z: 0.625}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.026, y: 1.203, z: 0.625}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.371, y: 0.289, z: 0.625}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
