name: mm_table_0092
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
          dimensions: [1.723, 0.981, 0.04]
        - type: box
          dimensions: [0.05, 0.05, 0.691]
        - type: box
          dimensions: [0.05, 0.05, 0.691]
        - type: box
          dimensions: [0.05, 0.05, 0.691]
        - type: box
          dimensions: [0.05, 0.05, 0.691]
      primitive_poses:
        - position: {x: -0.155, y: -0.117, z: 0.711}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.966, y: -0.558, z: 0.345}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.657, y: -0.558, z: 0.345}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.966, y: 0.324, z: 0.345}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.657, y: 0.324, z: 0.345}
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
          dimensions: [0.129, 0.029]
      primitive_poses:
        - position: {x: 0.585, y: 0.112, z: 0.796}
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
          dimensions: [0.18, 0.049]
      primitive_poses:
        - position: {x: 0.39, y: -0.212, z: 0.821}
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
          dimensions: [0.087, 0.084, 0.111]
      primitive_poses:
        - position: {x: 0.529, y: -0.404, z: 0.786}
          orientation: {x: 0.0, y: 0.0, z: -0.638848052381182, w: 0.7693329357103922}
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
          dimensions: [0.06, 0.099, 0.196]
      primitive_poses:
        - position: {x: -0.476, y: -0.496, z: 0.829}
          orientation: {x: 0.0, y: 0.0, z: 0.6533491900952613, w: 0.7570566925943303}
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
          dimensions: [0.089, 0.052, 0.081]
      primitive_poses:
        - position: {x: -0.883, y: -0.46, z: 0.772}
          orientation: {x: 0.0, y: 0.0, z: -0.171153178922117, w: 0.9852444312681263}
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
          dimensions: [0.116, 0.102, 0.102]
      primitive_poses:
        - position: {x: -0.888, y: -0.092, z: 0.782}
          orientation: {x: 0.0, y: 0.0, z: 0.5205542864488859, w: 0.8538285746329243}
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
          dimensions: [0.11, 0.063, 0.119]
      primitive_poses:
        - position: {x: -0.128, y: -0.349, z: 0.79}
          orientation: {x: 0.0, y: 0.0, z: 0.4662083594486727, w: 0.8846749491085283}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
