name: mm_deep_shelf_0080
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
          dimensions: [0.762, 1.656, 0.03]
        - type: box
          dimensions: [0.762, 1.656, 0.03]
        - type: box
          dimensions: [0.762, 1.656, 0.03]
        - type: box
          dimensions: [0.762, 1.656, 0.03]
        - type: box
          dimensions: [0.762, 0.03, 1.722]
        - type: box
          dimensions: [0.762, 0.03, 1.722]
        - type: box
          dimensions: [0.03, 1.716, 1.722]
      primitive_poses:
        - position: {x: 2.413, y: -0.928, z: 0.543}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.413, y: -0.928, z: 0.931}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.413, y: -0.928, z: 1.319}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.413, y: -0.928, z: 1.707}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.413, y: -1.771, z: 0.861}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.413, y: -0.085, z: 0.861}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.809, y: -0.928, z: 0.861}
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
          dimensions: [0.183, 0.098, 0.141]
      primitive_poses:
        - position: {x: 2.7, y: -1.48, z: 0.628}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
