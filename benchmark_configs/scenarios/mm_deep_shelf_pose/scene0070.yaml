name: mm_deep_shelf_0070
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
          dimensions: [0.625, 1.562, 0.03]
        - type: box
          dimensions: [0.625, 1.562, 0.03]
        - type: box
          dimensions: [0.625, 1.562, 0.03]
        - type: box
          dimensions: [0.625, 1.562, 0.03]
        - type: box
          dimensions: [0.625, 0.03, 1.605]
        - type: box
          dimensions: [0.625, 0.03, 1.605]
        - type: box
          dimensions: [0.03, 1.622, 1.605]
      primitive_poses:
        - position: {x: 2.112, y: 0.959, z: 0.349}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.112, y: 0.959, z: 0.763}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.112, y: 0.959, z: 1.176}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.112, y: 0.959, z: 1.59}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.112, y: 0.163, z: 0.803}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.112, y: 1.755, z: 0.803}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.439, y: 0.959, z: 0.803}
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
          dimensions: [0.091, 0.196, 0.118]
      primitive_poses:
        - position: {x: 2.311, y: 0.336, z: 0.423}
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
          dimensions: [0.132, 0.137, 0.121]
      primitive_poses:
        - position: {x: 2.328, y: 1.636, z: 1.252}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
