name: mm_table_0047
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
          dimensions: [1.776, 0.77, 0.04]
        - type: box
          dimensions: [0.05, 0.05, 0.731]
        - type: box
          dimensions: [0.05, 0.05, 0.731]
        - type: box
          dimensions: [0.05, 0.05, 0.731]
        - type: box
          dimensions: [0.05, 0.05, 0.731]
      primitive_poses:
        - position: {x: 0.213, y: 0.042, z: 0.751}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.625, y: -0.293, z: 0.365}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 1.051, y: -0.293, z: 0.365}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.625, y: 0.377, z: 0.365}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 1.051, y: 0.377, z: 0.365}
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
          dimensions: [0.102, 0.05, 0.135]
      primitive_poses:
        - position: {x: -0.465, y: -0.242, z: 0.838}
          orientation: {x: 0.0, y: 0.0, z: -0.11524337142178945, w: 0.9933372867980641}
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
          dimensions: [0.072, 0.088, 0.072]
      primitive_poses:
        - position: {x: 0.969, y: 0.263, z: 0.807}
          orientation: {x: 0.0, y: 0.0, z: -0.07243650366909361, w: 0.9973730259718263}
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
          dimensions: [0.194, 0.029]
      primitive_poses:
        - position: {x: 0.302, y: 0.075, z: 0.868}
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
          dimensions: [0.059, 0.052, 0.198]
      primitive_poses:
        - position: {x: 0.975, y: 0.095, z: 0.87}
          orientation: {x: 0.0, y: 0.0, z: 0.04947978791389212, w: 0.9987751251347804}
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
          dimensions: [0.071, 0.054, 0.159]
      primitive_poses:
        - position: {x: 0.97, y: 0.006, z: 0.85}
          orientation: {x: 0.0, y: 0.0, z: -0.21041554345184618, w: 0.9776120391412251}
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
          dimensions: [0.101, 0.049]
      primitive_poses:
        - position: {x: -0.466, y: -0.094, z: 0.822}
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
          dimensions: [0.118, 0.105, 0.127]
      primitive_poses:
        - position: {x: -0.411, y: -0.056, z: 0.834}
          orientation: {x: 0.0, y: 0.0, z: -0.14795480829501131, w: 0.9889941226834397}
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
          dimensions: [0.095, 0.118, 0.138]
      primitive_poses:
        - position: {x: -0.553, y: 0.191, z: 0.84}
          orientation: {x: 0.0, y: 0.0, z: 0.5269433002033014, w: 0.8499004402698315}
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
          dimensions: [0.09, 0.103, 0.101]
      primitive_poses:
        - position: {x: 0.651, y: 0.146, z: 0.821}
          orientation: {x: 0.0, y: 0.0, z: -0.030995035071904133, w: 0.999519538478809}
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
        - type: cylinder
          dimensions: [0.069, 0.049]
      primitive_poses:
        - position: {x: -0.369, y: -0.128, z: 0.806}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
