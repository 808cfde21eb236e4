name: nav_xytheta_0071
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
          dimensions: [7.224, 0.1, 1.5]
        - type: box
          dimensions: [7.224, 0.1, 1.5]
        - type: box
          dimensions: [0.1, 5.822, 1.5]
        - type: box
          dimensions: [0.1, 5.822, 1.5]
        - type: box
          dimensions: [0.1, 1.211, 1.5]
        - type: box
          dimensions: [0.1, 3.494, 1.5]
        - type: box
          dimensions: [1.001, 0.1, 1.5]
        - type: box
          dimensions: [0.449, 0.1, 1.5]
      primitive_poses:
        - position: {x: 0.0, y: -2.961, z: 0.75}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.0, y: 2.961, z: 0.75}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -3.562, y: 0.0, z: 0.75}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 3.562, y: 0.0, z: 0.75}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.629, y: -2.305, z: 0.75}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.629, y: 1.164, z: 0.75}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 1.179, y: 0.321, z: 0.75}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 3.287, y: 0.321, z: 0.75}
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
          dimensions: [1.26, 0.372, 1.8]
      primitive_poses:
        - position: {x: 2.458, y: 2.725, z: 0.9}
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
          dimensions: [1.145, 0.489, 1.8]
      primitive_poses:
        - position: {x: 1.43, y: -2.666, z: 0.9}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: shelf_2
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [1.157, 0.491, 1.8]
      primitive_poses:
        - position: {x: -1.811, y: 2.665, z: 0.9}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: shelf_3
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [1.28, 0.414, 1.8]
      primitive_poses:
        - position: {x: 2.636, y: -2.704, z: 0.9}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
