name: mm_table_0018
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
          dimensions: [1.595, 0.819, 0.04]
        - type: box
          dimensions: [0.05, 0.05, 0.726]
        - type: box
          dimensions: [0.05, 0.05, 0.726]
        - type: box
          dimensions: [0.05, 0.05, 0.726]
        - type: box
          dimensions: [0.05, 0.05, 0.726]
      primitive_poses:
        - position: {x: 0.062, y: 0.126, z: 0.746}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.685, y: -0.234, z: 0.363}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.81, y: -0.234, z: 0.363}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.685, y: 0.485, z: 0.363}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.81, y: 0.485, z: 0.363}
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
          dimensions: [0.09, 0.049]
      primitive_poses:
        - position: {x: 0.33, y: -0.021, z: 0.811}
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
          dimensions: [0.084, 0.069, 0.193]
      primitive_poses:
        - position: {x: -0.012, y: 0.27, z: 0.863}
          orientation: {x: 0.0, y: 0.0, z: 0.6548619957730966, w: 0.7557484809723913}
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
          dimensions: [0.107, 0.03]
      primitive_poses:
        - position: {x: 0.21, y: 0.243, z: 0.82}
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
          dimensions: [0.092, 0.097, 0.051]
      primitive_poses:
        - position: {x: -0.205, y: 0.254, z: 0.792}
          orientation: {x: 0.0, y: 0.0, z: -0.5634038352142586, w: 0.8261816497997668}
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
          dimensions: [0.079, 0.059, 0.189]
      primitive_poses:
        - position: {x: 0.314, y: 0.269, z: 0.861}
          orientation: {x: 0.0, y: 0.0, z: -0.20797085835162618, w: 0.9781350224158666}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
