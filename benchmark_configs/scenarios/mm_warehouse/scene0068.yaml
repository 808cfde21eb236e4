name: mm_warehouse_0068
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
          dimensions: [2.8, 0.453, 0.03]
        - type: box
          dimensions: [2.8, 0.453, 0.03]
        - type: box
          dimensions: [2.8, 0.453, 0.03]
        - type: box
          dimensions: [2.8, 0.453, 0.03]
        - type: box
          dimensions: [0.03, 0.453, 1.507]
        - type: box
          dimensions: [0.03, 0.453, 1.507]
        - type: box
          dimensions: [2.86, 0.03, 1.507]
        - type: box
          dimensions: [0.03, 0.453, 1.22]
        - type: box
          dimensions: [0.03, 0.453, 1.22]
      primitive_poses:
        - position: {x: -0.344, y: 1.149, z: 0.242}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.344, y: 1.149, z: 0.658}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.344, y: 1.149, z: 1.075}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.344, y: 1.149, z: 1.492}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 1.071, y: 1.149, z: 0.753}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -1.759, y: 1.149, z: 0.753}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.344, y: 1.39, z: 0.753}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.123, y: 1.149, z: 0.867}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.811, y: 1.149, z: 0.867}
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
          dimensions: [0.184, 0.199, 0.152]
      primitive_poses:
        - position: {x: 0.732, y: 1.255, z: 0.333}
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
          dimensions: [0.165, 0.17, 0.122]
      primitive_poses:
        - position: {x: 0.941, y: 1.225, z: 0.735}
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
          dimensions: [0.11, 0.152, 0.154]
      primitive_poses:
        - position: {x: -0.147, y: 1.278, z: 0.75}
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
          dimensions: [0.147, 0.117, 0.217]
      primitive_poses:
        - position: {x: -1.395, y: 1.269, z: 0.782}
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
          dimensions: [0.13, 0.083, 0.108]
      primitive_poses:
        - position: {x: 0.508, y: 1.24, z: 1.144}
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
          dimensions: [0.123, 0.126, 0.095]
      primitive_poses:
        - position: {x: -0.205, y: 1.287, z: 1.138}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: shelf_a_item_6
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.097, 0.158, 0.198]
      primitive_poses:
        - position: {x: -1.508, y: 1.23, z: 1.189}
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
          dimensions: [2.8, 0.453, 0.03]
        - type: box
          dimensions: [2.8, 0.453, 0.03]
        - type: box
          dimensions: [2.8, 0.453, 0.03]
        - type: box
          dimensions: [2.8, 0.453, 0.03]
        - type: box
          dimensions: [0.03, 0.453, 1.507]
        - type: box
          dimensions: [0.03, 0.453, 1.507]
        - type: box
          dimensions: [2.86, 0.03, 1.507]
        - type: box
          dimensions: [0.03, 0.453, 1.22]
        - type: box
          dimensions: [0.03, 0.453, 1.22]
      primitive_poses:
        - position: {x: -0.344, y: -1.149, z: 0.242}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.344, y: -1.149, z: 0.658}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.344, y: -1.149, z: 1.075}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.344, y: -1.149, z: 1.492}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -1.759, y: -1.149, z: 0.753}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 1.071, y: -1.149, z: 0.753}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.344, y: -1.39, z: 0.753}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.811, y: -1.149, z: 0.867}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.123, y: -1.149, z: 0.867}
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
          dimensions: [0.083, 0.111, 0.223]
      primitive_poses:
        - position: {x: -0.453, y: -1.248, z: 0.368}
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
          dimensions: [0.142, 0.09, 0.179]
      primitive_poses:
        - position: {x: 0.776, y: -1.274, z: 0.346}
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
          dimensions: [0.101, 0.167, 0.091]
      primitive_poses:
        - position: {x: -1.481, y: -1.228, z: 0.719}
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
          dimensions: [0.091, 0.092, 0.126]
      primitive_poses:
        - position: {x: -0.002, y: -1.284, z: 0.736}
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
          dimensions: [0.095, 0.159, 0.19]
      primitive_poses:
        - position: {x: 0.969, y: -1.231, z: 0.768}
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
          dimensions: [0.151, 0.168, 0.229]
      primitive_poses:
        - position: {x: -1.103, y: -1.285, z: 1.205}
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
          dimensions: [0.178, 0.109, 0.094]
      primitive_poses:
        - position: {x: -0.176, y: -1.289, z: 1.137}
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
          dimensions: [0.05, 0.05, 0.703]
        - type: box
          dimensions: [0.05, 0.05, 0.703]
        - type: box
          dimensions: [0.05, 0.05, 0.703]
        - type: box
          dimensions: [0.05, 0.05, 0.703]
      primitive_poses:
        - position: {x: 2.647, y: -0.071, z: 0.723}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.297, y: -0.421, z: 0.352}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.997, y: -0.421, z: 0.352}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.297, y: 0.279, z: 0.352}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.997, y: 0.279, z: 0.352}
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
        - position: {x: 4.347, y: 0.0, z: 1.0}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
