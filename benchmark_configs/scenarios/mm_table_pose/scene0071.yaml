name: mm_table_0071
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
          dimensions: [1.214, 0.733, 0.04]
        - type: box
          dimensions: [0.05, 0.05, 0.661]
        - type: box
          dimensions: [0.05, 0.05, 0.661]
        - type: box
          dimensions: [0.05, 0.05, 0.661]
        - type: box
          dimensions: [0.05, 0.05, 0.661]
      primitive_poses:
        - position: {x: -0.092, y: 0.007, z: 0.681}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.649, y: -0.309, z: 0.33}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.465, y: -0.309, z: 0.33}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.649, y: 0.324, z: 0.33}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.465, y: 0.324, z: 0.33}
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
          dimensions: [0.066, 0.103, 0.088]
      primitive_poses:
        - position: {x: -0.405, y: 0.044, z: 0.745}
          orientation: {x: 0.0, y: 0.0, z: 0.5167068002272901, w: 0.8561624160163044}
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
          dimensions: [0.063, 0.106, 0.075]
      primitive_poses:
        - position: {x: -0.583, y: 0.259, z: 0.738}
          orientation: {x: 0.0, y: 0.0, z: -0.7025681541412032, w: 0.7116164618575251}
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
          dimensions: [0.128, 0.045]
      primitive_poses:
        - position: {x: 0.409, y: 0.117, z: 0.765}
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
          dimensions: [0.106, 0.064, 0.19]
      primitive_poses:
        - position: {x: -0.258, y: -0.117, z: 0.795}
          orientation: {x: 0.0, y: 0.0, z: -0.6043900194769934, w: 0.7966885868120613}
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
          dimensions: [0.103, 0.077, 0.096]
      primitive_poses:
        - position: {x: -0.337, y: 0.098, z: 0.749}
          orientation: {x: 0.0, y: 0.0, z: 0.04448531459994692, w: 0.9990100383804678}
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
          dimensions: [0.136, 0.048]
      primitive_poses:
        - position: {x: -0.073, y: 0.255, z: 0.769}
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
          dimensions: [0.056, 0.052, 0.18]
      primitive_poses:
        - position: {x: 0.355, y: -0.01, z: 0.791}
          orientation: {x: 0.0, y: 0.0, z: -0.6091592433294148, w: 0.7930479281016595}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
