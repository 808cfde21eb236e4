name: mm_warehouse_0007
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
          dimensions: [2.75, 0.536, 0.03]
        - type: box
          dimensions: [2.75, 0.536, 0.03]
        - type: box
          dimensions: [2.75, 0.536, 0.03]
        - type: box
          dimensions: [2.75, 0.536, 0.03]
        - type: box
          dimensions: [0.03, 0.536, 1.571]
        - type: box
          dimensions: [0.03, 0.536, 1.571]
        - type: box
          dimensions: [2.81, 0.03, 1.571]
        - type: box
          dimensions: [0.03, 0.536, 1.247]
        - type: box
          dimensions: [0.03, 0.536, 1.247]
      primitive_poses:
        - position: {x: -0.329, y: 1.178, z: 0.278}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.329, y: 1.178, z: 0.704}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.329, y: 1.178, z: 1.13}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.329, y: 1.178, z: 1.556}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 1.06, y: 1.178, z: 0.785}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -1.719, y: 1.178, z: 0.785}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.329, y: 1.461, z: 0.785}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.129, y: 1.178, z: 0.917}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.788, y: 1.178, z: 0.917}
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
          dimensions: [0.117, 0.143, 0.189]
      primitive_poses:
        - position: {x: 0.416, y: 1.365, z: 0.388}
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
          dimensions: [0.138, 0.171, 0.193]
      primitive_poses:
        - position: {x: -0.359, y: 1.339, z: 0.816}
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
          dimensions: [0.14, 0.081, 0.081]
      primitive_poses:
        - position: {x: -0.206, y: 1.365, z: 1.185}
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
          dimensions: [2.75, 0.536, 0.03]
        - type: box
          dimensions: [2.75, 0.536, 0.03]
        - type: box
          dimensions: [2.75, 0.536, 0.03]
        - type: box
          dimensions: [2.75, 0.536, 0.03]
        - type: box
          dimensions: [0.03, 0.536, 1.571]
        - type: box
          dimensions: [0.03, 0.536, 1.571]
        - type: box
          dimensions: [2.81, 0.03, 1.571]
        - type: box
          dimensions: [0.03, 0.536, 1.247]
        - type: box
          dimensions: [0.03, 0.536, 1.247]
      primitive_poses:
        - position: {x: -0.329, y: -1.178, z: 0.278}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.329, y: -1.178, z: 0.704}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.329, y: -1.178, z: 1.13}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.329, y: -1.178, z: 1.556}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -1.719, y: -1.178, z: 0.785}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 1.06, y: -1.178, z: 0.785}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.329, y: -1.461, z: 0.785}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.788, y: -1.178, z: 0.917}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.129, y: -1.178, z: 0.917}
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
          dimensions: [0.117, 0.192, 0.16]
      primitive_poses:
        - position: {x: 0.282, y: -1.273, z: 0.373}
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
          dimensions: [0.152, 0.09, 0.213]
      primitive_poses:
        - position: {x: -1.058, y: -1.193, z: 0.826}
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
          dimensions: [0.177, 0.118, 0.097]
      primitive_poses:
        - position: {x: -0.385, y: -1.376, z: 0.768}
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
          dimensions: [0.121, 0.143, 0.205]
      primitive_poses:
        - position: {x: 0.629, y: -1.21, z: 0.822}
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
          dimensions: [0.097, 0.103, 0.129]
      primitive_poses:
        - position: {x: 0.91, y: -1.197, z: 1.21}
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
          dimensions: [0.05, 0.05, 0.733]
        - type: box
          dimensions: [0.05, 0.05, 0.733]
        - type: box
          dimensions: [0.05, 0.05, 0.733]
        - type: box
          dimensions: [0.05, 0.05, 0.733]
      primitive_poses:
        - position: {x: 2.255, y: 0.202, z: 0.753}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 1.905, y: -0.148, z: 0.367}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.605, y: -0.148, z: 0.367}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 1.905, y: 0.552, z: 0.367}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.605, y: 0.552, z: 0.367}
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
        - position: {x: 3.955, y: 0.0, z: 1.0}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
