name: mm_table_0083
fixed_frame_transforms:
  []
robot_state:
  joint_state:
    name: []
    position: []
world:
  collision_objects:
    - id: table
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [1.782, 0.722, 0.04]
        - type: box
          dimensions: [0.05, 0.05, 0.683]
        - type: box
          dimensions: [0.05, 0.05, 0.683]
        - type: box
          dimensions: [0.05, 0.05, 0.683]
        - type: box
          dimensions: [0.05, 0.05, 0.683]
      primitive_poses:
        - position: {x: 0.121, y: -0.12, z: 0.703}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.72, y: -0.431, z: 0.341}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.962, y: -0.431, z: 0.341}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.72, y: 0.191, z: 0.341}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.962, y: 0.191, z: 0.341}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: clutter_0
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: cylinder
          dimensions: [0.134, 0.035]
      primitive_poses:
        - position: {x: -0.448, y: -0.026, z: 0.79}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: clutter_1
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.081, 0.1, 0.145]
      primitive_poses:
        - position: {x: -0.167, y: -0.32, z: 0.795}
          orientation: {x: 0.0, y: 0.0, z: -0.06395631828030929, w: 0.99795269895523}
      meshes:
        []
      mesh_poses:
        []
    - id: clutter_2
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.119, 0.074, 0.114]
      primitive_poses:
        - position: {x: -0.171, y: -0.248, z: 0.78}
          orientation: {x: 0.0, y: 0.0, z: 0.29838488198977153, w: 0.9544456308244855}
      meshes:
        []
      mesh_poses:
        []
    - id: clutter_3
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.056, 0.077, 0.1]
      primitive_poses:
        - position: {x: -0.043, y: -0.036, z: 0.773}
          orientation: {x: 0.0, y: 0.0, z: -0.12566686854972925, w: 0.9920724964179307}
      meshes:
        []
      mesh_poses:
        []
    - id: clutter_4
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: cylinder
          dimensions: [0.158, 0.03]
      primitive_poses:
        - position: {x: 0.77, y: -0.203, z: 0.802}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
