name: mm_warehouse_0070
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
          dimensions: [3.082, 0.456, 0.03]
        - type: box
          dimensions: [3.082, 0.456, 0.03]
        - type: box
          dimensions: [3.082, 0.456, 0.03]
        - type: box
          dimensions: [3.082, 0.456, 0.03]
        - type: box
          dimensions: [0.03, 0.456, 1.647]
        - type: box
          dimensions: [0.03, 0.456, 1.647]
        - type: box
          dimensions: [3.142, 0.03, 1.647]
        - type: box
          dimensions: [0.03, 0.456, 1.235]
        - type: box
          dimensions: [0.03, 0.456, 1.235]
      primitive_poses:
        - position: {x: -0.095, y: 1.119, z: 0.368}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.095, y: 1.119, z: 0.789}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.095, y: 1.119, z: 1.211}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.095, y: 1.119, z: 1.632}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 1.461, y: 1.119, z: 0.824}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -1.652, y: 1.119, z: 0.824}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.095, y: 1.363, z: 0.824}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.418, y: 1.119, z: 1.0}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.609, y: 1.119, z: 1.0}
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
          dimensions: [0.109, 0.168, 0.126]
      primitive_poses:
        - position: {x: 0.04, y: 1.194, z: 0.446}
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
          dimensions: [0.103, 0.175, 0.18]
      primitive_poses:
        - position: {x: -0.943, y: 1.182, z: 0.473}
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
          dimensions: [0.154, 0.089, 0.215]
      primitive_poses:
        - position: {x: 1.353, y: 1.251, z: 0.912}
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
          dimensions: [0.188, 0.13, 0.21]
      primitive_poses:
        - position: {x: -0.969, y: 1.259, z: 0.909}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: shelf_a_item_4
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.172, 0.089, 0.174]
      primitive_poses:
        - position: {x: 0.04, y: 1.243, z: 1.313}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: shelf_a_item_5
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.107, 0.118, 0.168]
      primitive_poses:
        - position: {x: -1.499, y: 1.225, z: 1.31}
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
          dimensions: [3.082, 0.456, 0.03]
        - type: box
          dimensions: [3.082, 0.456, 0.03]
        - type: box
          dimensions: [3.082, 0.456, 0.03]
        - type: box
          dimensions: [3.082, 0.456, 0.03]
        - type: box
          dimensions: [0.03, 0.456, 1.647]
        - type: box
          dimensions: [0.03, 0.456, 1.647]
        - type: box
          dimensions: [3.142, 0.03, 1.647]
        - type: box
          dimensions: [0.03, 0.456, 1.235]
        - type: box
          dimensions: [0.03, 0.456, 1.235]
      primitive_poses:
        - position: {x: -0.095, y: -1.119, z: 0.368}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.095, y: -1.119, z: 0.789}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.095, y: -1.119, z: 1.211}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.095, y: -1.119, z: 1.632}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -1.652, y: -1.119, z: 0.824}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 1.461, y: -1.119, z: 0.824}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.095, y: -1.363, z: 0.824}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.609, y: -1.119, z: 1.0}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.418, y: -1.119, z: 1.0}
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
          dimensions: [0.153, 0.146, 0.119]
      primitive_poses:
        - position: {x: -1.216, y: -1.208, z: 0.442}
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
          dimensions: [0.096, 0.09, 0.13]
      primitive_poses:
        - position: {x: -0.146, y: -1.239, z: 0.448}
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
          dimensions: [0.127, 0.146, 0.134]
      primitive_poses:
        - position: {x: 1.131, y: -1.273, z: 0.45}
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
          dimensions: [0.152, 0.105, 0.161]
      primitive_poses:
        - position: {x: -0.45, y: -1.25, z: 0.885}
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
          dimensions: [0.124, 0.176, 0.189]
      primitive_poses:
        - position: {x: -1.414, y: -1.218, z: 1.321}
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
          dimensions: [0.102, 0.14, 0.2]
      primitive_poses:
        - position: {x: 0.112, y: -1.162, z: 1.326}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: shelf_b_item_6
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.161, 0.185, 0.116]
      primitive_poses:
        - position: {x: 1.339, y: -1.177, z: 1.284}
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
          dimensions: [0.05, 0.05, 0.679]
        - type: box
          dimensions: [0.05, 0.05, 0.679]
        - type: box
          dimensions: [0.05, 0.05, 0.679]
        - type: box
          dimensions: [0.05, 0.05, 0.679]
      primitive_poses:
        - position: {x: 2.79, y: -0.177, z: 0.699}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.44, y: -0.527, z: 0.34}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 3.14, y: -0.527, z: 0.34}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.44, y: 0.173, z: 0.34}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 3.14, y: 0.173, z: 0.34}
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
        - position: {x: 4.49, y: 0.0, z: 1.0}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
