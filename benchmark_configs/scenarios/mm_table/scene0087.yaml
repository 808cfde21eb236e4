name: mm_table_0087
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
          dimensions: [1.484, 0.908, 0.04]
        - type: box
          dimensions: [0.05, 0.05, 0.674]
        - type: box
          dimensions: [0.05, 0.05, 0.674]
        - type: box
          dimensions: [0.05, 0.05, 0.674]
        - type: box
          dimensions: [0.05, 0.05, 0.674]
      primitive_poses:
        - position: {x: 0.174, y: 0.033, z: 0.694}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.518, y: -0.371, z: 0.337}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.867, y: -0.371, z: 0.337}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.518, y: 0.437, z: 0.337}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.867, y: 0.437, z: 0.337}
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
          dimensions: [0.114, 0.109, 0.085]
      primitive_poses:
        - position: {x: 0.343, y: -0.297, z: 0.756}
          orientation: {x: 0.0, y: 0.0, z: 0.3367846841270458, w: 0.9415816887224634}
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
          dimensions: [0.17, 0.029]
      primitive_poses:
        - position: {x: 0.015, y: 0.247, z: 0.799}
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
          dimensions: [0.143, 0.035]
      primitive_poses:
        - position: {x: -0.483, y: -0.204, z: 0.786}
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
          dimensions: [0.063, 0.106, 0.196]
      primitive_poses:
        - position: {x: 0.187, y: -0.121, z: 0.812}
          orientation: {x: 0.0, y: 0.0, z: 0.012499674481709789, w: 0.9999218760172474}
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
          dimensions: [0.142, 0.037]
      primitive_poses:
        - position: {x: -0.148, y: 0.111, z: 0.785}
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
          dimensions: [0.071, 0.104, 0.107]
      primitive_poses:
        - position: {x: 0.618, y: -0.282, z: 0.767}
          orientation: {x: 0.0, y: 0.0, z: -0.2069926195068123, w: 0.9783425041720859}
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
          dimensions: [0.077, 0.087, 0.088]
      primitive_poses:
        - position: {x: -0.183, y: 0.293, z: 0.758}
          orientation: {x: 0.0, y: 0.0, z: 0.29552020666133955, w: 0.955336489125606}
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
          dimensions: [0.086, 0.059, 0.127]
      primitive_poses:
        - position: {x: 0.24, y: -0.302, z: 0.777}
          orientation: {x: 0.0, y: 0.0, z: 0.5366820960940573, w: 0.8437845268385105}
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
          dimensions: [0.098, 0.115, 0.176]
      primitive_poses:
        - position: {x: 0.697, y: -0.273, z: 0.802}
          orientation: {x: 0.0, y: 0.0, z: 0.5192729584437527, w: 0.8546084452128195}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
