name: mm_deep_shelf_0082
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
          dimensions: [0.696, 1.599, 0.03]
        - type: box
          dimensions: [0.696, 1.599, 0.03]
        - type: box
          dimensions: [0.696, 1.599, 0.03]
        - type: box
          dimensions: [0.696, 0.03, 1.149]
        - type: box
          dimensions: [0.696, 0.03, 1.149]
        - type: box
          dimensions: [0.03, 1.659, 1.149]
        - type: box
          dimensions: [0.696, 0.03, 0.756]
      primitive_poses:
        - position: {x: 2.285, y: 0.789, z: 0.349}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.285, y: 0.789, z: 0.741}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.285, y: 0.789, z: 1.134}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.285, y: -0.025, z: 0.575}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.285, y: 1.603, z: 0.575}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.649, y: 0.789, z: 0.575}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.285, y: 0.789, z: 0.741}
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
          dimensions: [0.189, 0.102, 0.241]
      primitive_poses:
        - position: {x: 2.521, y: 0.618, z: 0.484}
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
          dimensions: [0.192, 0.19, 0.182]
      primitive_poses:
        - position: {x: 2.515, y: 1.395, z: 0.847}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
