name: mm_deep_shelf_0100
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
          dimensions: [0.785, 1.458, 0.03]
        - type: box
          dimensions: [0.785, 1.458, 0.03]
        - type: box
          dimensions: [0.785, 1.458, 0.03]
        - type: box
          dimensions: [0.785, 0.03, 1.266]
        - type: box
          dimensions: [0.785, 0.03, 1.266]
        - type: box
          dimensions: [0.03, 1.518, 1.266]
      primitive_poses:
        - position: {x: 2.361, y: -0.542, z: 0.488}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.361, y: -0.542, z: 0.87}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.361, y: -0.542, z: 1.251}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.361, y: -1.286, z: 0.633}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.361, y: 0.202, z: 0.633}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.769, y: -0.542, z: 0.633}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
