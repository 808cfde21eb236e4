name: mm_passage_0073
fixed_frame_transforms:
  []
robot_state:
  joint_state:
    name: []
    position: []
world:
  collision_objects:
    - id: wall
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.443, 4.434, 2.0]
        - type: box
          dimensions: [0.443, 5.514, 2.0]
      primitive_poses:
        - position: {x: 0.203, y: -3.383, z: 1.0}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.203, y: 2.843, z: 1.0}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: beam
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.443, 1.252, 0.724]
      primitive_poses:
        - position: {x: 0.203, y: -0.54, z: 1.638}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: table
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.6, 0.8, 0.04]
        - type: box
          dimensions: [0.05, 0.05, 0.708]
        - type: box
          dimensions: [0.05, 0.05, 0.708]
        - type: box
          dimensions: [0.05, 0.05, 0.708]
        - type: box
          dimensions: [0.05, 0.05, 0.708]
      primitive_poses:
        - position: {x: 2.386, y: -0.48, z: 0.728}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.136, y: -0.83, z: 0.354}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.636, y: -0.83, z: 0.354}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.136, y: -0.13, z: 0.354}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.636, y: -0.13, z: 0.354}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: table_item_0
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: cylinder
          dimensions: [0.104, 0.049]
      primitive_poses:
        - position: {x: 2.287, y: -0.335, z: 0.8}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
