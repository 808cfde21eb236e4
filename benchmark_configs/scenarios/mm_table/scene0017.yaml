name: mm_table_0017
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
          dimensions: [1.788, 0.772, 0.04]
        - type: box
          dimensions: [0.05, 0.05, 0.721]
        - type: box
          dimensions: [0.05, 0.05, 0.721]
        - type: box
          dimensions: [0.05, 0.05, 0.721]
        - type: box
          dimensions: [0.05, 0.05, 0.721]
      primitive_poses:
        - position: {x: 0.166, y: 0.293, z: 0.741}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.678, y: -0.043, z: 0.361}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 1.01, y: -0.043, z: 0.361}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.678, y: 0.629, z: 0.361}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 1.01, y: 0.629, z: 0.361}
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
          dimensions: [0.053, 0.112, 0.065]
      primitive_poses:
        - position: {x: 0.833, y: 0.361, z: 0.794}
          orientation: {x: 0.0, y: 0.0, z: -0.6457460821575256, w: 0.7635522230851052}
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
          dimensions: [0.051, 0.076, 0.051]
      primitive_poses:
        - position: {x: 0.159, y: 0.05, z: 0.787}
          orientation: {x: 0.0, y: 0.0, z: 0.6867438401959113, w: 0.7268995102164897}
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
          dimensions: [0.204, 0.03]
      primitive_poses:
        - position: {x: 0.816, y: 0.14, z: 0.863}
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
          dimensions: [0.164, 0.049]
      primitive_poses:
        - position: {x: 0.091, y: 0.276, z: 0.843}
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
          dimensions: [0.187, 0.043]
      primitive_poses:
        - position: {x: 0.569, y: -0.011, z: 0.855}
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
          dimensions: [0.096, 0.052, 0.137]
      primitive_poses:
        - position: {x: 0.679, y: 0.199, z: 0.829}
          orientation: {x: 0.0, y: 0.0, z: -0.07492970727274234, w: 0.9971888181122075}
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
          dimensions: [0.077, 0.103, 0.086]
      primitive_poses:
        - position: {x: 0.842, y: 0.507, z: 0.804}
          orientation: {x: 0.0, y: 0.0, z: 0.2916965067365838, w: 0.9565109241183156}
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
          dimensions: [0.104, 0.118, 0.081]
      primitive_poses:
        - position: {x: 0.945, y: 0.513, z: 0.802}
          orientation: {x: 0.0, y: 0.0, z: -0.6303469108335782, w: 0.7763135783963624}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
