name: mm_deep_shelf_0036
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
          dimensions: [0.683, 1.44, 0.03]
        - type: box
          dimensions: [0.683, 1.44, 0.03]
        - type: box
          dimensions: [0.683, 1.44, 0.03]
        - type: box
          dimensions: [0.683, 1.44, 0.03]
        - type: box
          dimensions: [0.683, 0.03, 1.75]
        - type: box
          dimensions: [0.683, 0.03, 1.75]
        - type: box
          dimensions: [0.03, 1.5, 1.75]
        - type: box
          dimensions: [0.683, 0.03, 1.261]
      primitive_poses:
        - position: {x: 2.202, y: -0.116, z: 0.443}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.202, y: -0.116, z: 0.874}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.202, y: -0.116, z: 1.304}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.202, y: -0.116, z: 1.735}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.202, y: -0.852, z: 0.875}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.202, y: 0.619, z: 0.875}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.558, y: -0.116, z: 0.875}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.202, y: -0.116, z: 1.089}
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
          dimensions: [0.142, 0.083, 0.15]
      primitive_poses:
        - position: {x: 2.437, y: -0.251, z: 0.534}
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
          dimensions: [0.093, 0.095, 0.177]
      primitive_poses:
        - position: {x: 2.481, y: 0.45, z: 0.547}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: shelf_item_2
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.178, 0.084, 0.089]
      primitive_poses:
        - position: {x: 2.444, y: 0.006, z: 0.933}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: shelf_item_3
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.158, 0.122, 0.24]
      primitive_poses:
        - position: {x: 2.453, y: 0.358, z: 1.439}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
