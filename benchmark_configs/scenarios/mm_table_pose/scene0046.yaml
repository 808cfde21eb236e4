name: mm_table_0046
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
          dimensions: [1.627, 0.734, 0.04]
        - type: box
          dimensions: [0.05, 0.05, 0.707]
        - type: box
          dimensions: [0.05, 0.05, 0.707]
        - type: box
          dimensions: [0.05, 0.05, 0.707]
        - type: box
          dimensions: [0.05, 0.05, 0.707]
      primitive_poses:
        - position: {x: 0.113, y: 0.09, z: 0.727}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.651, y: -0.227, z: 0.353}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.876, y: -0.227, z: 0.353}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.651, y: 0.407, z: 0.353}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.876, y: 0.407, z: 0.353}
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
          dimensions: [0.068, 0.087, 0.14]
      primitive_poses:
        - position: {x: -0.151, y: 0.372, z: 0.817}
          orientation: {x: 0.0, y: 0.0, z: 0.41277624955082515, w: 0.9108324586919128}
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
          dimensions: [0.082, 0.05, 0.19]
      primitive_poses:
        - position: {x: -0.028, y: 0.213, z: 0.842}
          orientation: {x: 0.0, y: 0.0, z: -0.387114475290553, w: 0.9220316605304396}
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
          dimensions: [0.119, 0.098, 0.05]
      primitive_poses:
        - position: {x: -0.446, y: -0.018, z: 0.772}
          orientation: {x: 0.0, y: 0.0, z: 0.6111399574627966, w: 0.7915225533062031}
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
          dimensions: [0.195, 0.038]
      primitive_poses:
        - position: {x: -0.616, y: -0.125, z: 0.845}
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
          dimensions: [0.216, 0.049]
      primitive_poses:
        - position: {x: -0.389, y: -0.039, z: 0.855}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
