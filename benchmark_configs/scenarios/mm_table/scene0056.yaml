name: mm_table_0056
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
          dimensions: [1.633, 0.842, 0.04]
        - type: box
          dimensions: [0.05, 0.05, 0.72]
        - type: box
          dimensions: [0.05, 0.05, 0.72]
        - type: box
          dimensions: [0.05, 0.05, 0.72]
        - type: box
          dimensions: [0.05, 0.05, 0.72]
      primitive_poses:
        - position: {x: 0.173, y: 0.09, z: 0.74}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.593, y: -0.281, z: 0.36}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.94, y: -0.281, z: 0.36}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.593, y: 0.461, z: 0.36}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.94, y: 0.461, z: 0.36}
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
          dimensions: [0.211, 0.029]
      primitive_poses:
        - position: {x: 0.571, y: 0.024, z: 0.866}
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
          dimensions: [0.111, 0.118, 0.178]
      primitive_poses:
        - position: {x: 0.299, y: 0.186, z: 0.849}
          orientation: {x: 0.0, y: 0.0, z: 0.5757327134962648, w: 0.8176379654897563}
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
          dimensions: [0.092, 0.103, 0.191]
      primitive_poses:
        - position: {x: -0.311, y: -0.222, z: 0.856}
          orientation: {x: 0.0, y: 0.0, z: -0.13706714116038543, w: 0.9905617592124779}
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
          dimensions: [0.057, 0.117, 0.071]
      primitive_poses:
        - position: {x: -0.555, y: -0.052, z: 0.795}
          orientation: {x: 0.0, y: 0.0, z: 0.6816387600233341, w: 0.7316888688738209}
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
          dimensions: [0.221, 0.026]
      primitive_poses:
        - position: {x: 0.695, y: 0.142, z: 0.871}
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
          dimensions: [0.087, 0.092, 0.097]
      primitive_poses:
        - position: {x: 0.683, y: 0.096, z: 0.808}
          orientation: {x: 0.0, y: 0.0, z: -0.04698269807777454, w: 0.9988957033050712}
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
          dimensions: [0.108, 0.065, 0.108]
      primitive_poses:
        - position: {x: 0.362, y: -0.173, z: 0.814}
          orientation: {x: 0.0, y: 0.0, z: -0.6761319739532481, w: 0.7367805329934309}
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
          dimensions: [0.214, 0.039]
      primitive_poses:
        - position: {x: -0.469, y: 0.095, z: 0.867}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
