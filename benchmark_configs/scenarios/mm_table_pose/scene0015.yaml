name: mm_table_0015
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
          dimensions: [1.382, 0.847, 0.04]
        - type: box
          dimensions: [0.05, 0.05, 0.68]
        - type: box
          dimensions: [0.05, 0.05, 0.68]
        - type: box
          dimensions: [0.05, 0.05, 0.68]
        - type: box
          dimensions: [0.05, 0.05, 0.68]
      primitive_poses:
        - position: {x: -0.24, y: 0.133, z: 0.7}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.881, y: -0.24, z: 0.34}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.401, y: -0.24, z: 0.34}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.881, y: 0.507, z: 0.34}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.401, y: 0.507, z: 0.34}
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
          dimensions: [0.064, 0.096, 0.107]
      primitive_poses:
        - position: {x: -0.204, y: 0.46, z: 0.773}
          orientation: {x: 0.0, y: 0.0, z: 0.4009008819996285, w: 0.9161214345336103}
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
          dimensions: [0.208, 0.045]
      primitive_poses:
        - position: {x: -0.331, y: 0.179, z: 0.824}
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
          dimensions: [0.075, 0.084, 0.086]
      primitive_poses:
        - position: {x: 0.342, y: -0.187, z: 0.762}
          orientation: {x: 0.0, y: 0.0, z: -0.42458185889828404, w: 0.9053895543325412}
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
          dimensions: [0.117, 0.037]
      primitive_poses:
        - position: {x: -0.643, y: 0.146, z: 0.779}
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
        - type: box
          dimensions: [0.094, 0.115, 0.065]
      primitive_poses:
        - position: {x: -0.173, y: -0.036, z: 0.752}
          orientation: {x: 0.0, y: 0.0, z: -0.3102918306701935, w: 0.950641351835349}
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
          dimensions: [0.098, 0.116, 0.187]
      primitive_poses:
        - position: {x: 0.126, y: -0.114, z: 0.813}
          orientation: {x: 0.0, y: 0.0, z: -0.4577830363539354, w: 0.8890639412475188}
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
          dimensions: [0.053, 0.083, 0.05]
      primitive_poses:
        - position: {x: -0.713, y: -0.144, z: 0.745}
          orientation: {x: 0.0, y: 0.0, z: -0.646890683598449, w: 0.762582745329011}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
