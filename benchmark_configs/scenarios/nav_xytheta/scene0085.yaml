name: nav_xytheta_0085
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
          dimensions: [7.328, 0.1, 1.5]
        - type: box
          dimensions: [7.328, 0.1, 1.5]
        - type: box
          dimensions: [0.1, 5.306, 1.5]
        - type: box
          dimensions: [0.1, 5.306, 1.5]
        - type: box
          dimensions: [0.1, 0.355, 1.5]
        - type: box
          dimensions: [0.1, 3.657, 1.5]
        - type: box
          dimensions: [0.889, 0.1, 1.5]
        - type: box
          dimensions: [2.224, 0.1, 1.5]
      primitive_poses:
        - position: {x: 0.0, y: -2.703, z: 0.75}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.0, y: 2.703, z: 0.75}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -3.614, y: 0.0, z: 0.75}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 3.614, y: 0.0, z: 0.75}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.699, y: -2.475, z: 0.75}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.699, y: 0.824, z: 0.75}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.205, y: 0.032, z: 0.75}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.452, y: 0.032, z: 0.75}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
