name: mm_table_0007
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
          dimensions: [1.283, 0.98, 0.04]
        - type: box
          dimensions: [0.05, 0.05, 0.732]
        - type: box
          dimensions: [0.05, 0.05, 0.732]
        - type: box
          dimensions: [0.05, 0.05, 0.732]
        - type: box
          dimensions: [0.05, 0.05, 0.732]
      primitive_poses:
        - position: {x: -0.031, y: -0.242, z: 0.752}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.622, y: -0.682, z: 0.366}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.561, y: -0.682, z: 0.366}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.622, y: 0.198, z: 0.366}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.561, y: 0.198, z: 0.366}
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
          dimensions: [0.219, 0.048]
      primitive_poses:
        - position: {x: -0.291, y: -0.19, z: 0.882}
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
          dimensions: [0.108, 0.058, 0.06]
      primitive_poses:
        - position: {x: 0.291, y: -0.077, z: 0.801}
          orientation: {x: 0.0, y: 0.0, z: -0.6593846719714731, w: 0.751805729140895}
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
          dimensions: [0.093, 0.031]
      primitive_poses:
        - position: {x: -0.135, y: 0.105, z: 0.819}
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
          dimensions: [0.1, 0.053, 0.101]
      primitive_poses:
        - position: {x: -0.163, y: -0.54, z: 0.822}
          orientation: {x: 0.0, y: 0.0, z: 0.4227702318333701, w: 0.9062369067057237}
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
          dimensions: [0.064, 0.119, 0.095]
      primitive_poses:
        - position: {x: 0.071, y: -0.289, z: 0.819}
          orientation: {x: 0.0, y: 0.0, z: -0.43766491402284263, w: 0.8991381556987657}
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
          dimensions: [0.062, 0.093, 0.1]
      primitive_poses:
        - position: {x: 0.195, y: 0.016, z: 0.822}
          orientation: {x: 0.0, y: 0.0, z: 0.26432117842243014, w: 0.9644347124805172}
      meshes:
        []
      mesh_poses:
        []
    - id: clutter_6
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.075, 0.06, 0.101]
      primitive_poses:
        - position: {x: -0.409, y: -0.246, z: 0.822}
          orientation: {x: 0.0, y: 0.0, z: -0.4877408136251122, w: 0.8729884871659612}
      meshes:
        []
      mesh_poses:
        []
    - id: clutter_7
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.104, 0.054, 0.139]
      primitive_poses:
        - position: {x: 0.371, y: 0.013, z: 0.841}
          orientation: {x: 0.0, y: 0.0, z: 0.4452916857662519, w: 0.895385567555927}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
