name: mm_deep_shelf_0063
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
          dimensions: [0.79, 1.789, 0.03]
        - type: box
          dimensions: [0.79, 1.789, 0.03]
        - type: box
          dimensions: [0.79, 1.789, 0.03]
        - type: box
          dimensions: [0.79, 0.03, 1.35]
        - type: box
          dimensions: [0.79, 0.03, 1.35]
        - type: box
          dimensions: [0.03, 1.849, 1.35]
      primitive_poses:
        - position: {x: 2.179, y: -0.13, z: 0.565}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.179, y: -0.13, z: 0.95}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.179, y: -0.13, z: 1.335}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.179, y: -1.04, z: 0.675}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.179, y: 0.779, z: 0.675}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.589, y: -0.13, z: 0.675}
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
          dimensions: [0.192, 0.139, 0.158]
      primitive_poses:
        - position: {x: 2.469, y: -0.82, z: 1.044}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
