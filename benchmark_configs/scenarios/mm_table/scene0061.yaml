name: mm_table_0061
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
          dimensions: [1.574, 0.862, 0.04]
        - type: box
          dimensions: [0.05, 0.05, 0.711]
        - type: box
          dimensions: [0.05, 0.05, 0.711]
        - type: box
          dimensions: [0.05, 0.05, 0.711]
        - type: box
          dimensions: [0.05, 0.05, 0.711]
      primitive_poses:
        - position: {x: -0.179, y: 0.094, z: 0.731}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.916, y: -0.287, z: 0.356}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.558, y: -0.287, z: 0.356}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.916, y: 0.475, z: 0.356}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.558, y: 0.475, z: 0.356}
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
          dimensions: [0.07, 0.106, 0.186]
      primitive_poses:
        - position: {x: 0.249, y: 0.146, z: 0.844}
          orientation: {x: 0.0, y: 0.0, z: 0.33442967990568484, w: 0.9424207071144931}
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
          dimensions: [0.101, 0.119, 0.124]
      primitive_poses:
        - position: {x: 0.085, y: 0.41, z: 0.813}
          orientation: {x: 0.0, y: 0.0, z: -0.04698269807777454, w: 0.9988957033050712}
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
          dimensions: [0.063, 0.101, 0.15]
      primitive_poses:
        - position: {x: 0.053, y: 0.024, z: 0.826}
          orientation: {x: 0.0, y: 0.0, z: 0.34524516523619725, w: 0.9385125336835043}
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
          dimensions: [0.116, 0.096, 0.087]
      primitive_poses:
        - position: {x: -0.418, y: 0.384, z: 0.795}
          orientation: {x: 0.0, y: 0.0, z: -0.6480338295356072, w: 0.7616115517620617}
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
          dimensions: [0.143, 0.028]
      primitive_poses:
        - position: {x: -0.446, y: -0.063, z: 0.823}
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
          dimensions: [0.064, 0.03]
      primitive_poses:
        - position: {x: -0.25, y: 0.12, z: 0.783}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
