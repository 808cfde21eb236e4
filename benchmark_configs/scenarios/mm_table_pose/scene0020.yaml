name: mm_table_0020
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
          dimensions: [1.389, 0.91, 0.04]
        - type: box
          dimensions: [0.05, 0.05, 0.75]
        - type: box
          dimensions: [0.05, 0.05, 0.75]
        - type: box
          dimensions: [0.05, 0.05, 0.75]
        - type: box
          dimensions: [0.05, 0.05, 0.75]
      primitive_poses:
        - position: {x: 0.183, y: 0.166, z: 0.77}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.462, y: -0.239, z: 0.375}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.827, y: -0.239, z: 0.375}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.462, y: 0.571, z: 0.375}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.827, y: 0.571, z: 0.375}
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
          dimensions: [0.167, 0.034]
      primitive_poses:
        - position: {x: 0.011, y: 0.222, z: 0.874}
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
        - type: cylinder
          dimensions: [0.072, 0.036]
      primitive_poses:
        - position: {x: -0.241, y: 0.088, z: 0.826}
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
        - type: cylinder
          dimensions: [0.199, 0.049]
      primitive_poses:
        - position: {x: 0.76, y: 0.158, z: 0.89}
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
          dimensions: [0.061, 0.051, 0.094]
      primitive_poses:
        - position: {x: 0.461, y: 0.067, z: 0.837}
          orientation: {x: 0.0, y: 0.0, z: -0.33442967990568484, w: 0.9424207071144931}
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
          dimensions: [0.118, 0.089, 0.096]
      primitive_poses:
        - position: {x: -0.348, y: 0.027, z: 0.838}
          orientation: {x: 0.0, y: 0.0, z: 0.49035758032614846, w: 0.8715213384746726}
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
          dimensions: [0.098, 0.096, 0.2]
      primitive_poses:
        - position: {x: -0.383, y: -0.157, z: 0.89}
          orientation: {x: 0.0, y: 0.0, z: -0.41687080242921076, w: 0.9089657496748851}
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
          dimensions: [0.112, 0.079, 0.104]
      primitive_poses:
        - position: {x: -0.343, y: -0.145, z: 0.842}
          orientation: {x: 0.0, y: 0.0, z: -0.33207258549991303, w: 0.9432538353801712}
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
          dimensions: [0.077, 0.096, 0.131]
      primitive_poses:
        - position: {x: -0.036, y: 0.38, z: 0.855}
          orientation: {x: 0.0, y: 0.0, z: -0.6146956091498106, w: 0.7887644186269709}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
