name: nav_xytheta_0044
fixed_frame_transforms:
  []
robot_state:
  joint_state:
    name: []
    position: []
world:
  collision_objects:
    - id: walls
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [7.461, 0.1, 1.5]
        - type: box
          dimensions: [7.461, 0.1, 1.5]
        - type: box
          dimensions: [0.1, 5.629, 1.5]
        - type: box
          dimensions: [0.1, 5.629, 1.5]
        - type: box
          dimensions: [0.1, 4.118, 1.5]
        - type: box
          dimensions: [0.1, 0.385, 1.5]
        - type: box
          dimensions: [1.769, 0.1, 1.5]
        - type: box
          dimensions: [1.192, 0.1, 1.5]
      primitive_poses:
        - position: {x: 0.0, y: -2.864, z: 0.75}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.0, y: 2.864, z: 0.75}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -3.68, y: 0.0, z: 0.75}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 3.68, y: 0.0, z: 0.75}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.487, y: -0.756, z: 0.75}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.487, y: 2.622, z: 0.75}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.448, y: -0.042, z: 0.75}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 3.034, y: -0.042, z: 0.75}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: shelf_0
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [1.193, 0.401, 1.8]
      primitive_poses:
        - position: {x: 2.923, y: -2.614, z: 0.9}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: shelf_1
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [1.43, 0.386, 1.8]
      primitive_poses:
        - position: {x: 2.002, y: -2.622, z: 0.9}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: table_2
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.877, 0.89, 0.75]
      primitive_poses:
        - position: {x: -2.488, y: 0.135, z: 0.375}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
