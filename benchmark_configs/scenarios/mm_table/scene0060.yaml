name: mm_table_0060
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
          dimensions: [1.347, 0.737, 0.04]
        - type: box
          dimensions: [0.05, 0.05, 0.695]
        - type: box
          dimensions: [0.05, 0.05, 0.695]
        - type: box
          dimensions: [0.05, 0.05, 0.695]
        - type: box
          dimensions: [0.05, 0.05, 0.695]
      primitive_poses:
        - position: {x: 0.168, y: 0.043, z: 0.715}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.456, y: -0.275, z: 0.347}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.792, y: -0.275, z: 0.347}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.456, y: 0.361, z: 0.347}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.792, y: 0.361, z: 0.347}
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
          dimensions: [0.115, 0.085, 0.132]
      primitive_poses:
        - position: {x: 0.352, y: -0.009, z: 0.801}
          orientation: {x: 0.0, y: 0.0, z: 0.5699951890854754, w: 0.8216480295232339}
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
          dimensions: [0.083, 0.109, 0.139]
      primitive_poses:
        - position: {x: 0.371, y: -0.071, z: 0.804}
          orientation: {x: 0.0, y: 0.0, z: -0.657503099030421, w: 0.7534518397119967}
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
          dimensions: [0.246, 0.031]
      primitive_poses:
        - position: {x: -0.308, y: 0.045, z: 0.858}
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
          dimensions: [0.108, 0.029]
      primitive_poses:
        - position: {x: 0.713, y: 0.198, z: 0.789}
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
          dimensions: [0.117, 0.041]
      primitive_poses:
        - position: {x: 0.21, y: 0.012, z: 0.794}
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
        - type: box
          dimensions: [0.062, 0.063, 0.183]
      primitive_poses:
        - position: {x: -0.143, y: 0.0, z: 0.826}
          orientation: {x: 0.0, y: 0.0, z: 0.14003820517882434, w: 0.9901461008812252}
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
          dimensions: [0.154, 0.028]
      primitive_poses:
        - position: {x: -0.237, y: 0.016, z: 0.812}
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
        - type: cylinder
          dimensions: [0.153, 0.026]
      primitive_poses:
        - position: {x: 0.748, y: -0.175, z: 0.812}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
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
        - type: cylinder
          dimensions: [0.19, 0.027]
      primitive_poses:
        - position: {x: 0.477, y: -0.177, z: 0.83}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: clutter_9
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.092, 0.105, 0.105]
      primitive_poses:
        - position: {x: -0.351, y: 0.088, z: 0.787}
          orientation: {x: 0.0, y: 0.0, z: -0.5671159356365312, w: 0.8236379760229016}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
