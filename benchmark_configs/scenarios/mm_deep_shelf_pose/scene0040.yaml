name: mm_deep_shelf_0040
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
          dimensions: [0.664, 1.775, 0.03]
        - type: box
          dimensions: [0.664, 1.775, 0.03]
        - type: box
          dimensions: [0.664, 1.775, 0.03]
        - type: box
          dimensions: [0.664, 0.03, 1.285]
        - type: box
          dimensions: [0.664, 0.03, 1.285]
        - type: box
          dimensions: [0.03, 1.835, 1.285]
      primitive_poses:
        - position: {x: 2.24, y: -0.827, z: 0.479}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.24, y: -0.827, z: 0.874}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.24, y: -0.827, z: 1.27}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.24, y: -1.729, z: 0.643}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.24, y: 0.076, z: 0.643}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.587, y: -0.827, z: 0.643}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
