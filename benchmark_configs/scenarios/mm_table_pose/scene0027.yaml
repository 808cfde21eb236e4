name: mm_table_0027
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
          dimensions: [1.201, 0.971, 0.04]
        - type: box
          dimensions: [0.05, 0.05, 0.68]
        - type: box
          dimensions: [0.05, 0.05, 0.68]
        - type: box
          dimensions: [0.05, 0.05, 0.68]
        - type: box
          dimensions: [0.05, 0.05, 0.68]
      primitive_poses:
        - position: {x: -0.061, y: -0.252, z: 0.7}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.611, y: -0.687, z: 0.34}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.49, y: -0.687, z: 0.34}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.611, y: 0.184, z: 0.34}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.49, y: 0.184, z: 0.34}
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
          dimensions: [0.237, 0.035]
      primitive_poses:
        - position: {x: -0.082, y: -0.346, z: 0.839}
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
        - type: cylinder
          dimensions: [0.192, 0.048]
      primitive_poses:
        - position: {x: 0.411, y: -0.358, z: 0.816}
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
          dimensions: [0.168, 0.041]
      primitive_poses:
        - position: {x: 0.213, y: -0.327, z: 0.804}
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
        - type: box
          dimensions: [0.074, 0.052, 0.117]
      primitive_poses:
        - position: {x: -0.173, y: -0.495, z: 0.779}
          orientation: {x: 0.0, y: 0.0, z: -0.5383685906588541, w: 0.8427094757934073}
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
          dimensions: [0.056, 0.054, 0.176]
      primitive_poses:
        - position: {x: 0.115, y: 0.114, z: 0.808}
          orientation: {x: 0.0, y: 0.0, z: -0.7029238745362891, w: 0.7112650888430355}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
