name: mm_table_0001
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
          dimensions: [1.279, 0.931, 0.04]
        - type: box
          dimensions: [0.05, 0.05, 0.746]
        - type: box
          dimensions: [0.05, 0.05, 0.746]
        - type: box
          dimensions: [0.05, 0.05, 0.746]
        - type: box
          dimensions: [0.05, 0.05, 0.746]
      primitive_poses:
        - position: {x: 0.105, y: -0.24, z: 0.766}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.485, y: -0.655, z: 0.373}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.695, y: -0.655, z: 0.373}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.485, y: 0.176, z: 0.373}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.695, y: 0.176, z: 0.373}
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
          dimensions: [0.074, 0.076, 0.147]
      primitive_poses:
        - position: {x: 0.511, y: -0.254, z: 0.859}
          orientation: {x: 0.0, y: 0.0, z: -0.42684400360871283, w: 0.9043252714500934}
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
          dimensions: [0.109, 0.114, 0.129]
      primitive_poses:
        - position: {x: -0.075, y: -0.266, z: 0.85}
          orientation: {x: 0.0, y: 0.0, z: -0.35554770779272793, w: 0.9346581340165703}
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
          dimensions: [0.104, 0.025]
      primitive_poses:
        - position: {x: 0.591, y: -0.078, z: 0.838}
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
          dimensions: [0.06, 0.026]
      primitive_poses:
        - position: {x: 0.096, y: -0.04, z: 0.816}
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
          dimensions: [0.117, 0.034]
      primitive_poses:
        - position: {x: 0.57, y: -0.193, z: 0.845}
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
          dimensions: [0.056, 0.096, 0.109]
      primitive_poses:
        - position: {x: -0.287, y: -0.018, z: 0.84}
          orientation: {x: 0.0, y: 0.0, z: -0.043985804040905185, w: 0.9990321561605888}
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
          dimensions: [0.096, 0.092, 0.144]
      primitive_poses:
        - position: {x: 0.612, y: -0.23, z: 0.858}
          orientation: {x: 0.0, y: 0.0, z: 0.502510426234963, w: 0.8645711489086111}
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
          dimensions: [0.079, 0.109, 0.127]
      primitive_poses:
        - position: {x: 0.129, y: -0.615, z: 0.849}
          orientation: {x: 0.0, y: 0.0, z: -0.40593346087576293, w: 0.913902634497475}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
