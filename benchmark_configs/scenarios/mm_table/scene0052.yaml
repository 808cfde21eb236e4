name: mm_table_0052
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
          dimensions: [1.47, 0.754, 0.04]
        - type: box
          dimensions: [0.05, 0.05, 0.721]
        - type: box
          dimensions: [0.05, 0.05, 0.721]
        - type: box
          dimensions: [0.05, 0.05, 0.721]
        - type: box
          dimensions: [0.05, 0.05, 0.721]
      primitive_poses:
        - position: {x: 0.297, y: -0.299, z: 0.741}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.388, y: -0.625, z: 0.36}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.982, y: -0.625, z: 0.36}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.388, y: 0.028, z: 0.36}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.982, y: 0.028, z: 0.36}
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
          dimensions: [0.175, 0.043]
      primitive_poses:
        - position: {x: 0.083, y: -0.452, z: 0.849}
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
          dimensions: [0.057, 0.071, 0.168]
      primitive_poses:
        - position: {x: 0.237, y: -0.505, z: 0.845}
          orientation: {x: 0.0, y: 0.0, z: 0.3634793621824483, w: 0.9316022505701886}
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
          dimensions: [0.069, 0.041]
      primitive_poses:
        - position: {x: 0.187, y: -0.472, z: 0.796}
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
          dimensions: [0.078, 0.068, 0.152]
      primitive_poses:
        - position: {x: 0.065, y: -0.173, z: 0.837}
          orientation: {x: 0.0, y: 0.0, z: -0.6885589410051027, w: 0.7251803808446085}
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
          dimensions: [0.186, 0.047]
      primitive_poses:
        - position: {x: 0.596, y: -0.066, z: 0.854}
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
          dimensions: [0.113, 0.099, 0.131]
      primitive_poses:
        - position: {x: -0.269, y: -0.277, z: 0.826}
          orientation: {x: 0.0, y: 0.0, z: 0.6213778202299237, w: 0.783511074922562}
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
          dimensions: [0.137, 0.039]
      primitive_poses:
        - position: {x: 0.181, y: -0.179, z: 0.83}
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
          dimensions: [0.072, 0.073, 0.135]
      primitive_poses:
        - position: {x: 0.911, y: -0.17, z: 0.828}
          orientation: {x: 0.0, y: 0.0, z: -0.66984498971459, w: 0.7425009695308558}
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
          dimensions: [0.111, 0.066, 0.156]
      primitive_poses:
        - position: {x: 0.667, y: -0.164, z: 0.839}
          orientation: {x: 0.0, y: 0.0, z: -0.36813281054438163, w: 0.929773216327882}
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
          dimensions: [0.113, 0.104, 0.065]
      primitive_poses:
        - position: {x: 0.394, y: -0.343, z: 0.793}
          orientation: {x: 0.0, y: 0.0, z: -0.05097789437503237, w: 0.9986997818589368}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
