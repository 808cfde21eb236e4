name: mm_deep_shelf_0044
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
          dimensions: [0.664, 1.387, 0.03]
        - type: box
          dimensions: [0.664, 1.387, 0.03]
        - type: box
          dimensions: [0.664, 1.387, 0.03]
        - type: box
          dimensions: [0.664, 1.387, 0.03]
        - type: box
          dimensions: [0.664, 0.03, 1.879]
        - type: box
          dimensions: [0.664, 0.03, 1.879]
        - type: box
          dimensions: [0.03, 1.447, 1.879]
      primitive_poses:
        - position: {x: 2.419, y: -0.212, z: 0.509}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.419, y: -0.212, z: 0.961}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.419, y: -0.212, z: 1.412}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.419, y: -0.212, z: 1.864}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.419, y: -0.92, z: 0.939}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.419, y: 0.497, z: 0.939}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.766, y: -0.212, z: 0.939}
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
          dimensions: [0.164, 0.12, 0.085]
      primitive_poses:
        - position: {x: 2.646, y: -0.154, z: 0.567}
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
          dimensions: [0.187, 0.149, 0.233]
      primitive_poses:
        - position: {x: 2.647, y: -0.279, z: 1.544}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
