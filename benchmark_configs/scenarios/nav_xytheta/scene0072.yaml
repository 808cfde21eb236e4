name: nav_xytheta_0072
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
          dimensions: [7.374, 0.1, 1.5]
        - type: box
          dimensions: [7.374, 0.1, 1.5]
        - type: box
          dimensions: [0.1, 5.064, 1.5]
        - type: box
          dimensions: [0.1, 5.064, 1.5]
        - type: box
          dimensions: [0.1, 3.096, 1.5]
        - type: box
          dimensions: [0.1, 0.781, 1.5]
        - type: box
          dimensions: [0.873, 0.1, 1.5]
        - type: box
          dimensions: [1.753, 0.1, 1.5]
      primitive_poses:
        - position: {x: 0.0, y: -2.582, z: 0.75}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.0, y: 2.582, z: 0.75}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -3.637, y: 0.0, z: 0.75}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 3.637, y: 0.0, z: 0.75}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.286, y: -0.984, z: 0.75}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.286, y: 2.141, z: 0.75}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.2, y: 0.159, z: 0.75}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.71, y: 0.159, z: 0.75}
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
          dimensions: [1.377, 0.433, 1.8]
      primitive_poses:
        - position: {x: -2.511, y: 2.315, z: 0.9}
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
          dimensions: [1.479, 0.378, 1.8]
      primitive_poses:
        - position: {x: 1.82, y: -2.343, z: 0.9}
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
          dimensions: [1.451, 0.47, 1.8]
      primitive_poses:
        - position: {x: 1.673, y: -2.297, z: 0.9}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: table_3
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.805, 0.608, 0.75]
      primitive_poses:
        - position: {x: -1.633, y: -0.551, z: 0.375}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
