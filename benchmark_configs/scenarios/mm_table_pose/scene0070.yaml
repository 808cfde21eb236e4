name: mm_table_0070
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
          dimensions: [1.462, 0.754, 0.04]
        - type: box
          dimensions: [0.05, 0.05, 0.662]
        - type: box
          dimensions: [0.05, 0.05, 0.662]
        - type: box
          dimensions: [0.05, 0.05, 0.662]
        - type: box
          dimensions: [0.05, 0.05, 0.662]
      primitive_poses:
        - position: {x: 0.234, y: -0.074, z: 0.682}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.447, y: -0.401, z: 0.331}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.915, y: -0.401, z: 0.331}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.447, y: 0.253, z: 0.331}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.915, y: 0.253, z: 0.331}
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
          dimensions: [0.122, 0.039]
      primitive_poses:
        - position: {x: 0.848, y: -0.042, z: 0.763}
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
          dimensions: [0.102, 0.116, 0.152]
      primitive_poses:
        - position: {x: -0.398, y: 0.099, z: 0.778}
          orientation: {x: 0.0, y: 0.0, z: 0.33631385120421625, w: 0.941749963359802}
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
          dimensions: [0.09, 0.083, 0.103]
      primitive_poses:
        - position: {x: 0.311, y: -0.028, z: 0.753}
          orientation: {x: 0.0, y: 0.0, z: 0.03399344971195145, w: 0.9994220556785212}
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
          dimensions: [0.057, 0.102, 0.064]
      primitive_poses:
        - position: {x: -0.026, y: -0.339, z: 0.734}
          orientation: {x: 0.0, y: 0.0, z: -0.7054089918603247, w: 0.7088005038109103}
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
          dimensions: [0.093, 0.074, 0.15]
      primitive_poses:
        - position: {x: 0.698, y: 0.138, z: 0.777}
          orientation: {x: 0.0, y: 0.0, z: 0.2561140335348203, w: 0.9666465754486098}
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
          dimensions: [0.202, 0.04]
      primitive_poses:
        - position: {x: 0.131, y: 0.097, z: 0.803}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
