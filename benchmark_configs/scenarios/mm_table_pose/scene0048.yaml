name: mm_table_0048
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
          dimensions: [1.711, 0.964, 0.04]
        - type: box
          dimensions: [0.05, 0.05, 0.752]
        - type: box
          dimensions: [0.05, 0.05, 0.752]
        - type: box
          dimensions: [0.05, 0.05, 0.752]
        - type: box
          dimensions: [0.05, 0.05, 0.752]
      primitive_poses:
        - position: {x: -0.289, y: 0.185, z: 0.772}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -1.095, y: -0.247, z: 0.376}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.516, y: -0.247, z: 0.376}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -1.095, y: 0.617, z: 0.376}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.516, y: 0.617, z: 0.376}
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
          dimensions: [0.118, 0.092, 0.197]
      primitive_poses:
        - position: {x: 0.078, y: 0.411, z: 0.89}
          orientation: {x: 0.0, y: 0.0, z: -0.46000426332054073, w: 0.8879167065254076}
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
          dimensions: [0.247, 0.042]
      primitive_poses:
        - position: {x: -0.291, y: 0.482, z: 0.916}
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
          dimensions: [0.11, 0.105, 0.109]
      primitive_poses:
        - position: {x: -0.949, y: 0.096, z: 0.846}
          orientation: {x: 0.0, y: 0.0, z: -0.6533491900952613, w: 0.7570566925943303}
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
          dimensions: [0.058, 0.117, 0.083]
      primitive_poses:
        - position: {x: -0.373, y: 0.534, z: 0.833}
          orientation: {x: 0.0, y: 0.0, z: 0.20943782636787733, w: 0.9778219658436289}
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
          dimensions: [0.249, 0.046]
      primitive_poses:
        - position: {x: 0.003, y: -0.137, z: 0.917}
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
          dimensions: [0.132, 0.038]
      primitive_poses:
        - position: {x: -0.906, y: -0.195, z: 0.858}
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
        - type: box
          dimensions: [0.091, 0.091, 0.073]
      primitive_poses:
        - position: {x: -0.611, y: 0.09, z: 0.828}
          orientation: {x: 0.0, y: 0.0, z: -0.21530095309184671, w: 0.976547745682587}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
