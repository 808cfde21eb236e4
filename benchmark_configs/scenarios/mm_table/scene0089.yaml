name: mm_table_0089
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
          dimensions: [1.209, 0.82, 0.04]
        - type: box
          dimensions: [0.05, 0.05, 0.728]
        - type: box
          dimensions: [0.05, 0.05, 0.728]
        - type: box
          dimensions: [0.05, 0.05, 0.728]
        - type: box
          dimensions: [0.05, 0.05, 0.728]
      primitive_poses:
        - position: {x: -0.215, y: 0.119, z: 0.748}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.769, y: -0.241, z: 0.364}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.34, y: -0.241, z: 0.364}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.769, y: 0.479, z: 0.364}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.34, y: 0.479, z: 0.364}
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
          dimensions: [0.132, 0.034]
      primitive_poses:
        - position: {x: -0.085, y: -0.041, z: 0.834}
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
          dimensions: [0.089, 0.061, 0.095]
      primitive_poses:
        - position: {x: -0.485, y: -0.031, z: 0.815}
          orientation: {x: 0.0, y: 0.0, z: -0.5596803258835754, w: 0.8287085934264558}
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
          dimensions: [0.102, 0.082, 0.135]
      primitive_poses:
        - position: {x: -0.679, y: 0.319, z: 0.835}
          orientation: {x: 0.0, y: 0.0, z: -0.6365371822219679, w: 0.7712460149971067}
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
          dimensions: [0.117, 0.061, 0.15]
      primitive_poses:
        - position: {x: -0.15, y: 0.152, z: 0.843}
          orientation: {x: 0.0, y: 0.0, z: 0.08938056161743564, w: 0.9959975477906318}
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
          dimensions: [0.083, 0.065, 0.139]
      primitive_poses:
        - position: {x: -0.3, y: 0.196, z: 0.837}
          orientation: {x: 0.0, y: 0.0, z: 0.6438351856327738, w: 0.7651642005094147}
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
          dimensions: [0.105, 0.088, 0.112]
      primitive_poses:
        - position: {x: 0.162, y: 0.415, z: 0.824}
          orientation: {x: 0.0, y: 0.0, z: -0.5947864703206979, w: 0.8038837320927981}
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
          dimensions: [0.12, 0.053, 0.191]
      primitive_poses:
        - position: {x: -0.001, y: -0.136, z: 0.863}
          orientation: {x: 0.0, y: 0.0, z: 0.4390131283776897, w: 0.8984806470436824}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
