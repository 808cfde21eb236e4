name: mm_deep_shelf_0009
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
          dimensions: [0.664, 1.61, 0.03]
        - type: box
          dimensions: [0.664, 1.61, 0.03]
        - type: box
          dimensions: [0.664, 1.61, 0.03]
        - type: box
          dimensions: [0.664, 1.61, 0.03]
        - type: box
          dimensions: [0.664, 0.03, 1.724]
        - type: box
          dimensions: [0.664, 0.03, 1.724]
        - type: box
          dimensions: [0.03, 1.67, 1.724]
      primitive_poses:
        - position: {x: 2.065, y: -0.34, z: 0.436}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.065, y: -0.34, z: 0.86}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.065, y: -0.34, z: 1.285}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.065, y: -0.34, z: 1.709}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.065, y: -1.16, z: 0.862}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.065, y: 0.479, z: 0.862}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.412, y: -0.34, z: 0.862}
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
          dimensions: [0.132, 0.142, 0.098]
      primitive_poses:
        - position: {x: 2.325, y: -1.041, z: 0.924}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: shelf_item_1
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.118, 0.122, 0.194]
      primitive_poses:
        - position: {x: 2.277, y: -0.499, z: 1.397}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
