name: mm_deep_shelf_0026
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
          dimensions: [0.699, 1.757, 0.03]
        - type: box
          dimensions: [0.699, 1.757, 0.03]
        - type: box
          dimensions: [0.699, 1.757, 0.03]
        - type: box
          dimensions: [0.699, 0.03, 1.269]
        - type: box
          dimensions: [0.699, 0.03, 1.269]
        - type: box
          dimensions: [0.03, 1.817, 1.269]
        - type: box
          dimensions: [0.699, 0.03, 0.746]
      primitive_poses:
        - position: {x: 2.628, y: 0.909, z: 0.479}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.628, y: 0.909, z: 0.867}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.628, y: 0.909, z: 1.254}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.628, y: 0.015, z: 0.635}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.628, y: 1.802, z: 0.635}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.993, y: 0.909, z: 0.635}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.628, y: 0.909, z: 0.867}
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
          dimensions: [0.173, 0.18, 0.175]
      primitive_poses:
        - position: {x: 2.89, y: 0.731, z: 0.581}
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
          dimensions: [0.187, 0.133, 0.128]
      primitive_poses:
        - position: {x: 2.863, y: 1.403, z: 0.946}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
