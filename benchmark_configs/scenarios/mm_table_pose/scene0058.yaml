name: mm_table_0058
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
          dimensions: [1.586, 0.9, 0.04]
        - type: box
          dimensions: [0.05, 0.05, 0.709]
        - type: box
          dimensions: [0.05, 0.05, 0.709]
        - type: box
          dimensions: [0.05, 0.05, 0.709]
        - type: box
          dimensions: [0.05, 0.05, 0.709]
      primitive_poses:
        - position: {x: 0.206, y: -0.132, z: 0.729}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.537, y: -0.532, z: 0.354}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.949, y: -0.532, z: 0.354}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.537, y: 0.268, z: 0.354}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.949, y: 0.268, z: 0.354}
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
          dimensions: [0.053, 0.074, 0.181]
      primitive_poses:
        - position: {x: -0.371, y: -0.033, z: 0.839}
          orientation: {x: 0.0, y: 0.0, z: -0.2893043203660923, w: 0.95723717553045}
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
          dimensions: [0.21, 0.043]
      primitive_poses:
        - position: {x: -0.419, y: -0.211, z: 0.854}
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
        - type: box
          dimensions: [0.096, 0.093, 0.174]
      primitive_poses:
        - position: {x: -0.205, y: 0.021, z: 0.836}
          orientation: {x: 0.0, y: 0.0, z: 0.6914541463290466, w: 0.7224203509898994}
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
          dimensions: [0.225, 0.05]
      primitive_poses:
        - position: {x: -0.491, y: -0.173, z: 0.862}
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
          dimensions: [0.094, 0.114, 0.108]
      primitive_poses:
        - position: {x: -0.227, y: -0.267, z: 0.803}
          orientation: {x: 0.0, y: 0.0, z: 0.044984814037660234, w: 0.9989876708478425}
      meshes:
        []
      mesh_poses:
        []
    - id: clutter_5
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.077, 0.077, 0.105]
      primitive_poses:
        - position: {x: 0.5, y: 0.006, z: 0.802}
          orientation: {x: 0.0, y: 0.0, z: 0.14498716458129457, w: 0.9894335359723141}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
