name: mm_table_0016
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
          dimensions: [1.257, 0.73, 0.04]
        - type: box
          dimensions: [0.05, 0.05, 0.751]
        - type: box
          dimensions: [0.05, 0.05, 0.751]
        - type: box
          dimensions: [0.05, 0.05, 0.751]
        - type: box
          dimensions: [0.05, 0.05, 0.751]
      primitive_poses:
        - position: {x: -0.21, y: 0.1, z: 0.771}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.788, y: -0.215, z: 0.375}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.369, y: -0.215, z: 0.375}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.788, y: 0.415, z: 0.375}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.369, y: 0.415, z: 0.375}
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
          dimensions: [0.177, 0.045]
      primitive_poses:
        - position: {x: -0.566, y: -0.071, z: 0.88}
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
          dimensions: [0.087, 0.101, 0.192]
      primitive_poses:
        - position: {x: 0.251, y: 0.103, z: 0.887}
          orientation: {x: 0.0, y: 0.0, z: -0.6910928497368356, w: 0.7227659877461166}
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
          dimensions: [0.091, 0.029]
      primitive_poses:
        - position: {x: 0.329, y: -0.002, z: 0.837}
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
          dimensions: [0.115, 0.079, 0.155]
      primitive_poses:
        - position: {x: 0.281, y: 0.38, z: 0.868}
          orientation: {x: 0.0, y: 0.0, z: 0.08091145555199805, w: 0.9967212932211577}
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
          dimensions: [0.205, 0.048]
      primitive_poses:
        - position: {x: -0.265, y: 0.107, z: 0.894}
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
          dimensions: [0.086, 0.079, 0.059]
      primitive_poses:
        - position: {x: -0.573, y: 0.203, z: 0.82}
          orientation: {x: 0.0, y: 0.0, z: -0.6051864057360395, w: 0.7960837985490559}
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
          dimensions: [0.104, 0.089, 0.156]
      primitive_poses:
        - position: {x: 0.276, y: -0.021, z: 0.868}
          orientation: {x: 0.0, y: 0.0, z: -0.20454611894254918, w: 0.9788569278630767}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
