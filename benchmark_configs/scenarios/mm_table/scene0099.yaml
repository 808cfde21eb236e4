name: mm_table_0099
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
          dimensions: [1.498, 0.963, 0.04]
        - type: box
          dimensions: [0.05, 0.05, 0.755]
        - type: box
          dimensions: [0.05, 0.05, 0.755]
        - type: box
          dimensions: [0.05, 0.05, 0.755]
        - type: box
          dimensions: [0.05, 0.05, 0.755]
      primitive_poses:
        - position: {x: 0.129, y: -0.262, z: 0.775}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.57, y: -0.694, z: 0.378}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.828, y: -0.694, z: 0.378}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.57, y: 0.169, z: 0.378}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.828, y: 0.169, z: 0.378}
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
          dimensions: [0.054, 0.063, 0.178]
      primitive_poses:
        - position: {x: -0.007, y: -0.596, z: 0.884}
          orientation: {x: 0.0, y: 0.0, z: 0.5903561359624938, w: 0.807142882475856}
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
          dimensions: [0.164, 0.047]
      primitive_poses:
        - position: {x: 0.423, y: -0.355, z: 0.877}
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
          dimensions: [0.119, 0.061, 0.057]
      primitive_poses:
        - position: {x: 0.756, y: -0.323, z: 0.824}
          orientation: {x: 0.0, y: 0.0, z: -0.05147723787291893, w: 0.9986741680753413}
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
          dimensions: [0.067, 0.061, 0.171]
      primitive_poses:
        - position: {x: 0.149, y: -0.566, z: 0.881}
          orientation: {x: 0.0, y: 0.0, z: -0.6794406293371915, w: 0.7337304894890774}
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
          dimensions: [0.186, 0.027]
      primitive_poses:
        - position: {x: -0.242, y: -0.426, z: 0.888}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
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
        - type: cylinder
          dimensions: [0.141, 0.039]
      primitive_poses:
        - position: {x: 0.49, y: -0.659, z: 0.866}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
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
        - type: cylinder
          dimensions: [0.129, 0.036]
      primitive_poses:
        - position: {x: 0.527, y: -0.444, z: 0.86}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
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
          dimensions: [0.105, 0.057, 0.143]
      primitive_poses:
        - position: {x: 0.342, y: -0.583, z: 0.867}
          orientation: {x: 0.0, y: 0.0, z: -0.6221610204853769, w: 0.7828893054503903}
      meshes:
        []
      mesh_poses:
        []
    - id: clutter_8
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.116, 0.106, 0.052]
      primitive_poses:
        - position: {x: -0.19, y: -0.129, z: 0.822}
          orientation: {x: 0.0, y: 0.0, z: 0.3894183423086505, w: 0.9210609940028851}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
