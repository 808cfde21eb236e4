name: mm_table_0096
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
          dimensions: [1.622, 0.721, 0.04]
        - type: box
          dimensions: [0.05, 0.05, 0.708]
        - type: box
          dimensions: [0.05, 0.05, 0.708]
        - type: box
          dimensions: [0.05, 0.05, 0.708]
        - type: box
          dimensions: [0.05, 0.05, 0.708]
      primitive_poses:
        - position: {x: 0.147, y: -0.224, z: 0.728}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.614, y: -0.535, z: 0.354}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.909, y: -0.535, z: 0.354}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.614, y: 0.086, z: 0.354}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.909, y: 0.086, z: 0.354}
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
          dimensions: [0.088, 0.1, 0.099]
      primitive_poses:
        - position: {x: 0.213, y: -0.062, z: 0.797}
          orientation: {x: 0.0, y: 0.0, z: -0.3894183423086505, w: 0.9210609940028851}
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
          dimensions: [0.072, 0.025]
      primitive_poses:
        - position: {x: -0.49, y: -0.068, z: 0.784}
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
          dimensions: [0.118, 0.076, 0.134]
      primitive_poses:
        - position: {x: 0.432, y: -0.249, z: 0.815}
          orientation: {x: 0.0, y: 0.0, z: 0.4331637711763425, w: 0.9013152319473411}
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
          dimensions: [0.112, 0.035]
      primitive_poses:
        - position: {x: 0.469, y: -0.249, z: 0.804}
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
        - type: cylinder
          dimensions: [0.226, 0.045]
      primitive_poses:
        - position: {x: 0.043, y: -0.348, z: 0.861}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
