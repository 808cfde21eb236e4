name: mm_table_0041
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
          dimensions: [1.408, 0.793, 0.04]
        - type: box
          dimensions: [0.05, 0.05, 0.677]
        - type: box
          dimensions: [0.05, 0.05, 0.677]
        - type: box
          dimensions: [0.05, 0.05, 0.677]
        - type: box
          dimensions: [0.05, 0.05, 0.677]
      primitive_poses:
        - position: {x: 0.254, y: -0.082, z: 0.697}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.4, y: -0.428, z: 0.339}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.908, y: -0.428, z: 0.339}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.4, y: 0.265, z: 0.339}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.908, y: 0.265, z: 0.339}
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
          dimensions: [0.213, 0.048]
      primitive_poses:
        - position: {x: -0.06, y: -0.315, z: 0.824}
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
          dimensions: [0.076, 0.063, 0.098]
      primitive_poses:
        - position: {x: 0.705, y: 0.136, z: 0.766}
          orientation: {x: 0.0, y: 0.0, z: 0.4054764588358723, w: 0.9141054869816291}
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
          dimensions: [0.129, 0.027]
      primitive_poses:
        - position: {x: 0.299, y: 0.083, z: 0.782}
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
          dimensions: [0.117, 0.072, 0.086]
      primitive_poses:
        - position: {x: -0.369, y: 0.043, z: 0.76}
          orientation: {x: 0.0, y: 0.0, z: -0.33631385120421625, w: 0.941749963359802}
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
          dimensions: [0.073, 0.087, 0.195]
      primitive_poses:
        - position: {x: 0.747, y: -0.272, z: 0.815}
          orientation: {x: 0.0, y: 0.0, z: -0.524816904618953, w: 0.8512151412105995}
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
          dimensions: [0.109, 0.104, 0.164]
      primitive_poses:
        - position: {x: -0.168, y: -0.32, z: 0.799}
          orientation: {x: 0.0, y: 0.0, z: -0.22846432821521653, w: 0.9735522845400599}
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
          dimensions: [0.166, 0.038]
      primitive_poses:
        - position: {x: -0.164, y: -0.14, z: 0.8}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
