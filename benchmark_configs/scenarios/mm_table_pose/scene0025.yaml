name: mm_table_0025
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
          dimensions: [1.493, 0.831, 0.04]
        - type: box
          dimensions: [0.05, 0.05, 0.738]
        - type: box
          dimensions: [0.05, 0.05, 0.738]
        - type: box
          dimensions: [0.05, 0.05, 0.738]
        - type: box
          dimensions: [0.05, 0.05, 0.738]
      primitive_poses:
        - position: {x: 0.174, y: -0.211, z: 0.758}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.523, y: -0.577, z: 0.369}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.87, y: -0.577, z: 0.369}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.523, y: 0.154, z: 0.369}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.87, y: 0.154, z: 0.369}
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
          dimensions: [0.102, 0.114, 0.078]
      primitive_poses:
        - position: {x: 0.49, y: -0.028, z: 0.818}
          orientation: {x: 0.0, y: 0.0, z: 0.6491755173969224, w: 0.7606386445694422}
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
          dimensions: [0.1, 0.097, 0.166]
      primitive_poses:
        - position: {x: -0.202, y: -0.293, z: 0.861}
          orientation: {x: 0.0, y: 0.0, z: -0.45911611675988895, w: 0.8883762667537444}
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
          dimensions: [0.219, 0.046]
      primitive_poses:
        - position: {x: -0.08, y: -0.512, z: 0.888}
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
          dimensions: [0.088, 0.088, 0.165]
      primitive_poses:
        - position: {x: -0.05, y: -0.039, z: 0.861}
          orientation: {x: 0.0, y: 0.0, z: 0.6434525230690634, w: 0.7654860224432948}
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
          dimensions: [0.237, 0.037]
      primitive_poses:
        - position: {x: 0.701, y: 0.005, z: 0.897}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
