name: mm_deep_shelf_0049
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
          dimensions: [0.675, 1.278, 0.03]
        - type: box
          dimensions: [0.675, 1.278, 0.03]
        - type: box
          dimensions: [0.675, 1.278, 0.03]
        - type: box
          dimensions: [0.675, 1.278, 0.03]
        - type: box
          dimensions: [0.675, 0.03, 1.77]
        - type: box
          dimensions: [0.675, 0.03, 1.77]
        - type: box
          dimensions: [0.03, 1.338, 1.77]
      primitive_poses:
        - position: {x: 2.518, y: -0.682, z: 0.519}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.518, y: -0.682, z: 0.931}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.518, y: -0.682, z: 1.343}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.518, y: -0.682, z: 1.755}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.518, y: -1.336, z: 0.885}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.518, y: -0.028, z: 0.885}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.871, y: -0.682, z: 0.885}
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
          dimensions: [0.185, 0.129, 0.245]
      primitive_poses:
        - position: {x: 2.736, y: -0.528, z: 0.656}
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
          dimensions: [0.136, 0.171, 0.192]
      primitive_poses:
        - position: {x: 2.776, y: -0.733, z: 1.042}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
