name: mm_table_0012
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
          dimensions: [1.351, 0.754, 0.04]
        - type: box
          dimensions: [0.05, 0.05, 0.695]
        - type: box
          dimensions: [0.05, 0.05, 0.695]
        - type: box
          dimensions: [0.05, 0.05, 0.695]
        - type: box
          dimensions: [0.05, 0.05, 0.695]
      primitive_poses:
        - position: {x: -0.276, y: 0.01, z: 0.715}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.902, y: -0.317, z: 0.347}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.349, y: -0.317, z: 0.347}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.902, y: 0.337, z: 0.347}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.349, y: 0.337, z: 0.347}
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
          dimensions: [0.157, 0.033]
      primitive_poses:
        - position: {x: -0.548, y: 0.101, z: 0.814}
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
          dimensions: [0.085, 0.12, 0.1]
      primitive_poses:
        - position: {x: -0.574, y: -0.008, z: 0.785}
          orientation: {x: 0.0, y: 0.0, z: 0.5192729584437527, w: 0.8546084452128195}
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
          dimensions: [0.062, 0.028]
      primitive_poses:
        - position: {x: 0.042, y: 0.01, z: 0.766}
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
          dimensions: [0.249, 0.029]
      primitive_poses:
        - position: {x: -0.232, y: -0.209, z: 0.859}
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
          dimensions: [0.103, 0.033]
      primitive_poses:
        - position: {x: -0.744, y: -0.128, z: 0.787}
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
          dimensions: [0.095, 0.056, 0.141]
      primitive_poses:
        - position: {x: -0.849, y: -0.053, z: 0.805}
          orientation: {x: 0.0, y: 0.0, z: 0.24643492329232836, w: 0.9691593411724948}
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
          dimensions: [0.149, 0.043]
      primitive_poses:
        - position: {x: -0.233, y: 0.271, z: 0.81}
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
          dimensions: [0.118, 0.115, 0.18]
      primitive_poses:
        - position: {x: -0.532, y: -0.074, z: 0.825}
          orientation: {x: 0.0, y: 0.0, z: -0.3903392084399883, w: 0.9206711151950209}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
