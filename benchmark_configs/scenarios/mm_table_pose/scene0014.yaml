name: mm_table_0014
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
          dimensions: [1.492, 0.909, 0.04]
        - type: box
          dimensions: [0.05, 0.05, 0.697]
        - type: box
          dimensions: [0.05, 0.05, 0.697]
        - type: box
          dimensions: [0.05, 0.05, 0.697]
        - type: box
          dimensions: [0.05, 0.05, 0.697]
      primitive_poses:
        - position: {x: 0.263, y: 0.139, z: 0.717}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.433, y: -0.266, z: 0.348}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.958, y: -0.266, z: 0.348}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.433, y: 0.544, z: 0.348}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.958, y: 0.544, z: 0.348}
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
          dimensions: [0.222, 0.046]
      primitive_poses:
        - position: {x: -0.21, y: 0.166, z: 0.848}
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
          dimensions: [0.08, 0.119, 0.052]
      primitive_poses:
        - position: {x: 0.234, y: -0.006, z: 0.763}
          orientation: {x: 0.0, y: 0.0, z: -0.5838801704830624, w: 0.811839852752173}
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
          dimensions: [0.08, 0.044]
      primitive_poses:
        - position: {x: -0.141, y: 0.474, z: 0.777}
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
          dimensions: [0.094, 0.051, 0.122]
      primitive_poses:
        - position: {x: -0.216, y: 0.427, z: 0.797}
          orientation: {x: 0.0, y: 0.0, z: 0.2570805518921551, w: 0.9663899781345132}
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
          dimensions: [0.147, 0.045]
      primitive_poses:
        - position: {x: 0.926, y: 0.325, z: 0.811}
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
          dimensions: [0.117, 0.056, 0.105]
      primitive_poses:
        - position: {x: 0.662, y: 0.248, z: 0.789}
          orientation: {x: 0.0, y: 0.0, z: 0.5197001977394362, w: 0.8543487019183624}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
