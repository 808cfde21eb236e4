name: mm_table_0013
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
          dimensions: [1.426, 0.94, 0.04]
        - type: box
          dimensions: [0.05, 0.05, 0.675]
        - type: box
          dimensions: [0.05, 0.05, 0.675]
        - type: box
          dimensions: [0.05, 0.05, 0.675]
        - type: box
          dimensions: [0.05, 0.05, 0.675]
      primitive_poses:
        - position: {x: 0.025, y: 0.061, z: 0.695}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.638, y: -0.359, z: 0.337}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.688, y: -0.359, z: 0.337}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.638, y: 0.481, z: 0.337}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.688, y: 0.481, z: 0.337}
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
          dimensions: [0.235, 0.028]
      primitive_poses:
        - position: {x: -0.062, y: -0.082, z: 0.833}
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
          dimensions: [0.054, 0.106, 0.15]
      primitive_poses:
        - position: {x: -0.322, y: 0.305, z: 0.79}
          orientation: {x: 0.0, y: 0.0, z: 0.5999991129650036, w: 0.8000006652754789}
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
          dimensions: [0.053, 0.066, 0.184]
      primitive_poses:
        - position: {x: -0.37, y: 0.132, z: 0.806}
          orientation: {x: 0.0, y: 0.0, z: 0.690007923682462, w: 0.7238018135203984}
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
          dimensions: [0.108, 0.049]
      primitive_poses:
        - position: {x: 0.373, y: -0.114, z: 0.769}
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
          dimensions: [0.216, 0.03]
      primitive_poses:
        - position: {x: -0.436, y: -0.19, z: 0.823}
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
          dimensions: [0.089, 0.114, 0.093]
      primitive_poses:
        - position: {x: -0.198, y: 0.353, z: 0.761}
          orientation: {x: 0.0, y: 0.0, z: 0.17509277691431824, w: 0.9845519384331295}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
