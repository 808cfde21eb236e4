name: mm_warehouse_0082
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
          dimensions: [2.81, 0.466, 0.03]
        - type: box
          dimensions: [2.81, 0.466, 0.03]
        - type: box
          dimensions: [2.81, 0.466, 0.03]
        - type: box
          dimensions: [2.81, 0.466, 0.03]
        - type: box
          dimensions: [0.03, 0.466, 1.484]
        - type: box
          dimensions: [0.03, 0.466, 1.484]
        - type: box
          dimensions: [2.87, 0.03, 1.484]
        - type: box
          dimensions: [0.03, 0.466, 1.195]
        - type: box
          dimensions: [0.03, 0.466, 1.195]
      primitive_poses:
        - position: {x: -0.367, y: 1.085, z: 0.244}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.367, y: 1.085, z: 0.652}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.367, y: 1.085, z: 1.061}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.367, y: 1.085, z: 1.469}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 1.053, y: 1.085, z: 0.742}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -1.787, y: 1.085, z: 0.742}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.367, y: 1.333, z: 0.742}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.101, y: 1.085, z: 0.857}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.835, y: 1.085, z: 0.857}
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
          dimensions: [0.086, 0.163, 0.227]
      primitive_poses:
        - position: {x: 0.83, y: 1.237, z: 0.373}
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
          dimensions: [0.095, 0.164, 0.136]
      primitive_poses:
        - position: {x: -0.712, y: 1.15, z: 0.327}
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
          dimensions: [0.19, 0.15, 0.242]
      primitive_poses:
        - position: {x: -1.469, y: 1.166, z: 0.788}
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
          dimensions: [0.141, 0.1, 0.222]
      primitive_poses:
        - position: {x: 0.73, y: 1.129, z: 1.187}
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
          dimensions: [0.095, 0.14, 0.093]
      primitive_poses:
        - position: {x: -0.407, y: 1.196, z: 1.122}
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
          dimensions: [0.197, 0.171, 0.223]
      primitive_poses:
        - position: {x: -1.083, y: 1.161, z: 1.187}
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
          dimensions: [2.81, 0.466, 0.03]
        - type: box
          dimensions: [2.81, 0.466, 0.03]
        - type: box
          dimensions: [2.81, 0.466, 0.03]
        - type: box
          dimensions: [2.81, 0.466, 0.03]
        - type: box
          dimensions: [0.03, 0.466, 1.484]
        - type: box
          dimensions: [0.03, 0.466, 1.484]
        - type: box
          dimensions: [2.87, 0.03, 1.484]
        - type: box
          dimensions: [0.03, 0.466, 1.195]
        - type: box
          dimensions: [0.03, 0.466, 1.195]
      primitive_poses:
        - position: {x: -0.367, y: -1.085, z: 0.244}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.367, y: -1.085, z: 0.652}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.367, y: -1.085, z: 1.061}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.367, y: -1.085, z: 1.469}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -1.787, y: -1.085, z: 0.742}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 1.053, y: -1.085, z: 0.742}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.367, y: -1.333, z: 0.742}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.835, y: -1.085, z: 0.857}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.101, y: -1.085, z: 0.857}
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
          dimensions: [0.163, 0.102, 0.09]
      primitive_poses:
        - position: {x: -1.245, y: -1.123, z: 0.304}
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
          dimensions: [0.126, 0.108, 0.101]
      primitive_poses:
        - position: {x: -0.296, y: -1.155, z: 0.309}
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
          dimensions: [0.188, 0.082, 0.11]
      primitive_poses:
        - position: {x: 0.631, y: -1.277, z: 0.314}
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
          dimensions: [0.1, 0.154, 0.246]
      primitive_poses:
        - position: {x: -1.144, y: -1.123, z: 0.791}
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
          dimensions: [0.144, 0.171, 0.222]
      primitive_poses:
        - position: {x: 0.799, y: -1.204, z: 0.779}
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
          dimensions: [0.161, 0.195, 0.235]
      primitive_poses:
        - position: {x: -1.167, y: -1.126, z: 1.193}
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
          dimensions: [0.122, 0.164, 0.228]
      primitive_poses:
        - position: {x: 0.693, y: -1.141, z: 1.19}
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
          dimensions: [0.05, 0.05, 0.752]
        - type: box
          dimensions: [0.05, 0.05, 0.752]
        - type: box
          dimensions: [0.05, 0.05, 0.752]
        - type: box
          dimensions: [0.05, 0.05, 0.752]
      primitive_poses:
        - position: {x: 2.559, y: 0.034, z: 0.772}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.209, y: -0.316, z: 0.376}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.909, y: -0.316, z: 0.376}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.209, y: 0.384, z: 0.376}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.909, y: 0.384, z: 0.376}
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
        - position: {x: 4.259, y: 0.0, z: 1.0}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
