name: mm_deep_shelf_0006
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
          dimensions: [0.755, 1.76, 0.03]
        - type: box
          dimensions: [0.755, 1.76, 0.03]
        - type: box
          dimensions: [0.755, 1.76, 0.03]
        - type: box
          dimensions: [0.755, 0.03, 1.463]
        - type: box
          dimensions: [0.755, 0.03, 1.463]
        - type: box
          dimensions: [0.03, 1.82, 1.463]
        - type: box
          dimensions: [0.755, 0.03, 0.873]
      primitive_poses:
        - position: {x: 2.347, y: 0.397, z: 0.544}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.347, y: 0.397, z: 0.996}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.347, y: 0.397, z: 1.448}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.347, y: -0.498, z: 0.731}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.347, y: 1.292, z: 0.731}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.739, y: 0.397, z: 0.731}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.347, y: 0.397, z: 0.996}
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
          dimensions: [0.198, 0.087, 0.189]
      primitive_poses:
        - position: {x: 2.624, y: -0.117, z: 0.654}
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
          dimensions: [0.124, 0.187, 0.151]
      primitive_poses:
        - position: {x: 2.596, y: 0.801, z: 0.635}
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
          dimensions: [0.179, 0.139, 0.098]
      primitive_poses:
        - position: {x: 2.616, y: -0.212, z: 1.06}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
