name: mm_warehouse_0033
fixed_frame_transforms:
  []
robot_state:
  joint_state:
    name: []
    position: []
world:
  collision_objects:
    - id: shelf_a
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [2.839, 0.451, 0.03]
        - type: box
          dimensions: [2.839, 0.451, 0.03]
        - type: box
          dimensions: [2.839, 0.451, 0.03]
        - type: box
          dimensions: [2.839, 0.451, 0.03]
        - type: box
          dimensions: [0.03, 0.451, 1.471]
        - type: box
          dimensions: [0.03, 0.451, 1.471]
        - type: box
          dimensions: [2.899, 0.03, 1.471]
        - type: box
          dimensions: [0.03, 0.451, 1.113]
        - type: box
          dimensions: [0.03, 0.451, 1.113]
      primitive_poses:
        - position: {x: -0.335, y: 1.229, z: 0.312}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.335, y: 1.229, z: 0.693}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.335, y: 1.229, z: 1.074}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.335, y: 1.229, z: 1.456}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 1.099, y: 1.229, z: 0.735}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -1.77, y: 1.229, z: 0.735}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.335, y: 1.469, z: 0.735}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.138, y: 1.229, z: 0.884}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.808, y: 1.229, z: 0.884}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: shelf_a_item_0
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.166, 0.199, 0.245]
      primitive_poses:
        - position: {x: -0.696, y: 1.321, z: 0.45}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: shelf_a_item_1
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.143, 0.116, 0.194]
      primitive_poses:
        - position: {x: -1.175, y: 1.346, z: 0.424}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: shelf_a_item_2
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.177, 0.123, 0.211]
      primitive_poses:
        - position: {x: -1.182, y: 1.297, z: 0.814}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: shelf_a_item_3
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.197, 0.086, 0.231]
      primitive_poses:
        - position: {x: 0.485, y: 1.341, z: 1.205}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: shelf_b
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [2.839, 0.451, 0.03]
        - type: box
          dimensions: [2.839, 0.451, 0.03]
        - type: box
          dimensions: [2.839, 0.451, 0.03]
        - type: box
          dimensions: [2.839, 0.451, 0.03]
        - type: box
          dimensions: [0.03, 0.451, 1.471]
        - type: box
          dimensions: [0.03, 0.451, 1.471]
        - type: box
          dimensions: [2.899, 0.03, 1.471]
        - type: box
          dimensions: [0.03, 0.451, 1.113]
        - type: box
          dimensions: [0.03, 0.451, 1.113]
      primitive_poses:
        - position: {x: -0.335, y: -1.229, z: 0.312}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.335, y: -1.229, z: 0.693}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.335, y: -1.229, z: 1.074}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.335, y: -1.229, z: 1.456}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -1.77, y: -1.229, z: 0.735}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 1.099, y: -1.229, z: 0.735}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.335, y: -1.469, z: 0.735}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.808, y: -1.229, z: 0.884}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.138, y: -1.229, z: 0.884}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: shelf_b_item_0
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.145, 0.186, 0.16]
      primitive_poses:
        - position: {x: -0.149, y: -1.317, z: 0.407}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: shelf_b_item_1
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.141, 0.09, 0.236]
      primitive_poses:
        - position: {x: 0.368, y: -1.32, z: 0.445}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: shelf_b_item_2
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.125, 0.182, 0.124]
      primitive_poses:
        - position: {x: -1.247, y: -1.294, z: 0.77}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: shelf_b_item_3
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.136, 0.102, 0.098]
      primitive_poses:
        - position: {x: 0.788, y: -1.315, z: 0.757}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: shelf_b_item_4
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.09, 0.129, 0.17]
      primitive_poses:
        - position: {x: -1.471, y: -1.282, z: 1.174}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: shelf_b_item_5
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.199, 0.135, 0.091]
      primitive_poses:
        - position: {x: 0.45, y: -1.379, z: 1.135}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: table
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.8, 0.8, 0.04]
        - type: box
          dimensions: [0.05, 0.05, 0.663]
        - type: box
          dimensions: [0.05, 0.05, 0.663]
        - type: box
          dimensions: [0.05, 0.05, 0.663]
        - type: box
          dimensions: [0.05, 0.05, 0.663]
      primitive_poses:
        - position: {x: 2.477, y: -0.23, z: 0.683}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.127, y: -0.58, z: 0.331}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.827, y: -0.58, z: 0.331}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.127, y: 0.12, z: 0.331}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.827, y: 0.12, z: 0.331}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: back_wall
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.2, 6.0, 2.0]
      primitive_poses:
        - position: {x: 4.177, y: 0.0, z: 1.0}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
