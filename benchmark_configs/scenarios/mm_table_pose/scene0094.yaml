name: mm_table_0094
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
          dimensions: [1.309, 0.987, 0.04]
        - type: box
          dimensions: [0.05, 0.05, 0.759]
        - type: box
          dimensions: [0.05, 0.05, 0.759]
        - type: box
          dimensions: [0.05, 0.05, 0.759]
        - type: box
          dimensions: [0.05, 0.05, 0.759]
      primitive_poses:
        - position: {x: -0.208, y: -0.044, z: 0.779}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.813, y: -0.487, z: 0.379}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.397, y: -0.487, z: 0.379}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.813, y: 0.4, z: 0.379}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.397, y: 0.4, z: 0.379}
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
        - type: box
          dimensions: [0.097, 0.06, 0.193]
      primitive_poses:
        - position: {x: -0.113, y: -0.195, z: 0.895}
          orientation: {x: 0.0, y: 0.0, z: 0.6653779534537484, w: 0.7465066503774106}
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
        - type: cylinder
          dimensions: [0.188, 0.027]
      primitive_poses:
        - position: {x: 0.224, y: -0.219, z: 0.893}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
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
        - type: cylinder
          dimensions: [0.23, 0.039]
      primitive_poses:
        - position: {x: -0.268, y: 0.161, z: 0.914}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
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
        - type: cylinder
          dimensions: [0.1, 0.047]
      primitive_poses:
        - position: {x: 0.037, y: -0.091, z: 0.849}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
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
        - type: box
          dimensions: [0.086, 0.059, 0.133]
      primitive_poses:
        - position: {x: -0.218, y: 0.332, z: 0.865}
          orientation: {x: 0.0, y: 0.0, z: -0.20160863210696928, w: 0.9794661604465754}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
