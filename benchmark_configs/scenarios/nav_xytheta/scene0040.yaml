name: nav_xytheta_0040
fixed_frame_transforms:
  []
robot_state:
  joint_state:
    name: []
    position: []
world:
  collision_objects:
    - id: walls
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [8.084, 0.1, 1.5]
        - type: box
          dimensions: [8.084, 0.1, 1.5]
        - type: box
          dimensions: [0.1, 5.546, 1.5]
        - type: box
          dimensions: [0.1, 5.546, 1.5]
        - type: box
          dimensions: [0.1, 3.504, 1.5]
        - type: box
          dimensions: [0.1, 0.766, 1.5]
        - type: box
          dimensions: [1.988, 0.1, 1.5]
        - type: box
          dimensions: [1.089, 0.1, 1.5]
      primitive_poses:
        - position: {x: 0.0, y: -2.823, z: 0.75}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.0, y: 2.823, z: 0.75}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -3.992, y: 0.0, z: 0.75}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 3.992, y: 0.0, z: 0.75}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.523, y: -1.021, z: 0.75}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.523, y: 2.39, z: 0.75}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.521, y: 0.276, z: 0.75}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 3.398, y: 0.276, z: 0.75}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: shelf_0
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [1.266, 0.381, 1.8]
      primitive_poses:
        - position: {x: -3.024, y: 2.583, z: 0.9}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: shelf_1
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [1.196, 0.379, 1.8]
      primitive_poses:
        - position: {x: 0.188, y: -2.584, z: 0.9}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: shelf_2
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [1.517, 0.385, 1.8]
      primitive_poses:
        - position: {x: 2.747, y: 2.581, z: 0.9}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: shelf_3
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [1.163, 0.467, 1.8]
      primitive_poses:
        - position: {x: -1.891, y: -2.54, z: 0.9}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
