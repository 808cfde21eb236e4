name: mm_table_0029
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
          dimensions: [1.651, 0.861, 0.04]
        - type: box
          dimensions: [0.05, 0.05, 0.677]
        - type: box
          dimensions: [0.05, 0.05, 0.677]
        - type: box
          dimensions: [0.05, 0.05, 0.677]
        - type: box
          dimensions: [0.05, 0.05, 0.677]
      primitive_poses:
        - position: {x: 0.108, y: 0.097, z: 0.697}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.668, y: -0.284, z: 0.339}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.884, y: -0.284, z: 0.339}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.668, y: 0.477, z: 0.339}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.884, y: 0.477, z: 0.339}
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
          dimensions: [0.062, 0.116, 0.075]
      primitive_poses:
        - position: {x: 0.027, y: 0.019, z: 0.755}
          orientation: {x: 0.0, y: 0.0, z: -0.6396170657646707, w: 0.76869370309805}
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
          dimensions: [0.107, 0.118, 0.087]
      primitive_poses:
        - position: {x: 0.394, y: 0.322, z: 0.761}
          orientation: {x: 0.0, y: 0.0, z: 0.187385676709985, w: 0.9822864185989446}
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
          dimensions: [0.071, 0.078, 0.185]
      primitive_poses:
        - position: {x: -0.232, y: -0.219, z: 0.81}
          orientation: {x: 0.0, y: 0.0, z: -0.4313602755869477, w: 0.9021797562822791}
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
          dimensions: [0.086, 0.08, 0.073]
      primitive_poses:
        - position: {x: -0.602, y: 0.053, z: 0.754}
          orientation: {x: 0.0, y: 0.0, z: -0.5907596335924009, w: 0.8068476035273155}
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
          dimensions: [0.078, 0.112, 0.17]
      primitive_poses:
        - position: {x: 0.337, y: 0.39, z: 0.802}
          orientation: {x: 0.0, y: 0.0, z: -0.3396079094261556, w: 0.9405670990711913}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
