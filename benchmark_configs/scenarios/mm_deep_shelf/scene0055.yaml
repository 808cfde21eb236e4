name: mm_deep_shelf_0055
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
          dimensions: [0.61, 1.782, 0.03]
        - type: box
          dimensions: [0.61, 1.782, 0.03]
        - type: box
          dimensions: [0.61, 1.782, 0.03]
        - type: box
          dimensions: [0.61, 0.03, 1.245]
        - type: box
          dimensions: [0.61, 0.03, 1.245]
        - type: box
          dimensions: [0.03, 1.842, 1.245]
        - type: box
          dimensions: [0.61, 0.03, 0.827]
      primitive_poses:
        - position: {x: 2.511, y: 0.46, z: 0.373}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.511, y: 0.46, z: 0.802}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.511, y: 0.46, z: 1.23}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.511, y: -0.446, z: 0.623}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.511, y: 1.366, z: 0.623}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.83, y: 0.46, z: 0.623}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.511, y: 0.46, z: 0.802}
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
          dimensions: [0.158, 0.192, 0.136]
      primitive_poses:
        - position: {x: 2.719, y: 0.123, z: 0.456}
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
          dimensions: [0.195, 0.188, 0.216]
      primitive_poses:
        - position: {x: 2.689, y: 0.329, z: 0.925}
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
          dimensions: [0.08, 0.096, 0.243]
      primitive_poses:
        - position: {x: 2.735, y: 1.081, z: 0.938}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
