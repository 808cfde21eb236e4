name: nav_xytheta_0100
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
          dimensions: [8.016, 0.1, 1.5]
        - type: box
          dimensions: [8.016, 0.1, 1.5]
        - type: box
          dimensions: [0.1, 5.139, 1.5]
        - type: box
          dimensions: [0.1, 5.139, 1.5]
        - type: box
          dimensions: [0.1, 0.922, 1.5]
        - type: box
          dimensions: [0.1, 3.078, 1.5]
        - type: box
          dimensions: [2.083, 0.1, 1.5]
        - type: box
          dimensions: [0.976, 0.1, 1.5]
      primitive_poses:
        - position: {x: 0.0, y: -2.619, z: 0.75}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.0, y: 2.619, z: 0.75}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -3.958, y: 0.0, z: 0.75}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 3.958, y: 0.0, z: 0.75}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.495, y: -2.108, z: 0.75}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.495, y: 1.03, z: 0.75}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.597, y: -0.014, z: 0.75}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 3.42, y: -0.014, z: 0.75}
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
          dimensions: [1.378, 0.376, 1.8]
      primitive_poses:
        - position: {x: 0.71, y: 2.381, z: 0.9}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
