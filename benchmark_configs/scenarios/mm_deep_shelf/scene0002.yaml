name: mm_deep_shelf_0002
fixed_frame_transforms:
  []
robot_state:
  joint_state:
    name: []
    position: []
world:
  collision_objects:
    - id: shelf
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.771, 1.539, 0.03]
        - type: box
          dimensions: [0.771, 1.539, 0.03]
        - type: box
          dimensions: [0.771, 1.539, 0.03]
        - type: box
          dimensions: [0.771, 1.539, 0.03]
        - type: box
          dimensions: [0.771, 0.03, 1.67]
        - type: box
          dimensions: [0.771, 0.03, 1.67]
        - type: box
          dimensions: [0.03, 1.599, 1.67]
        - type: box
          dimensions: [0.771, 0.03, 1.121]
      primitive_poses:
        - position: {x: 2.419, y: 0.165, z: 0.504}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.419, y: 0.165, z: 0.888}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.419, y: 0.165, z: 1.271}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.419, y: 0.165, z: 1.655}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.419, y: -0.62, z: 0.835}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.419, y: 0.949, z: 0.835}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.819, y: 0.165, z: 0.835}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.419, y: 0.165, z: 1.079}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: shelf_item_0
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.117, 0.13, 0.244]
      primitive_poses:
        - position: {x: 2.741, y: -0.469, z: 0.641}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: shelf_item_1
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.136, 0.081, 0.101]
      primitive_poses:
        - position: {x: 2.691, y: 0.78, z: 0.953}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: shelf_item_2
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.163, 0.101, 0.213]
      primitive_poses:
        - position: {x: 2.706, y: -0.472, z: 1.392}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: shelf_item_3
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.083, 0.154, 0.19]
      primitive_poses:
        - position: {x: 2.677, y: 0.815, z: 1.381}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
