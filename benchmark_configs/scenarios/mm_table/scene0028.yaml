name: mm_table_0028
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
          dimensions: [1.753, 0.976, 0.04]
        - type: box
          dimensions: [0.05, 0.05, 0.754]
        - type: box
          dimensions: [0.05, 0.05, 0.754]
        - type: box
          dimensions: [0.05, 0.05, 0.754]
        - type: box
          dimensions: [0.05, 0.05, 0.754]
      primitive_poses:
        - position: {x: 0.208, y: -0.275, z: 0.774}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.618, y: -0.713, z: 0.377}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 1.035, y: -0.713, z: 0.377}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.618, y: 0.162, z: 0.377}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 1.035, y: 0.162, z: 0.377}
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
          dimensions: [0.21, 0.036]
      primitive_poses:
        - position: {x: 0.361, y: -0.184, z: 0.899}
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
          dimensions: [0.239, 0.048]
      primitive_poses:
        - position: {x: 0.332, y: -0.307, z: 0.914}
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
          dimensions: [0.065, 0.035]
      primitive_poses:
        - position: {x: 0.628, y: -0.587, z: 0.827}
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
          dimensions: [0.069, 0.076, 0.162]
      primitive_poses:
        - position: {x: 0.899, y: 0.032, z: 0.875}
          orientation: {x: 0.0, y: 0.0, z: 0.1573434347274905, w: 0.9875439451225226}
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
          dimensions: [0.102, 0.106, 0.138]
      primitive_poses:
        - position: {x: 0.933, y: -0.377, z: 0.863}
          orientation: {x: 0.0, y: 0.0, z: 0.5708165519804865, w: 0.8210776236051671}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
