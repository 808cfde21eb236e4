name: mm_deep_shelf_0032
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
          dimensions: [0.751, 1.453, 0.03]
        - type: box
          dimensions: [0.751, 1.453, 0.03]
        - type: box
          dimensions: [0.751, 1.453, 0.03]
        - type: box
          dimensions: [0.751, 1.453, 0.03]
        - type: box
          dimensions: [0.751, 0.03, 1.73]
        - type: box
          dimensions: [0.751, 0.03, 1.73]
        - type: box
          dimensions: [0.03, 1.513, 1.73]
      primitive_poses:
        - position: {x: 2.673, y: 0.413, z: 0.403}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.673, y: 0.413, z: 0.84}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.673, y: 0.413, z: 1.278}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.673, y: 0.413, z: 1.715}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.673, y: -0.329, z: 0.865}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.673, y: 1.154, z: 0.865}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 3.063, y: 0.413, z: 0.865}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
