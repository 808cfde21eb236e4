name: mm_deep_shelf_0019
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
          dimensions: [0.753, 1.561, 0.03]
        - type: box
          dimensions: [0.753, 1.561, 0.03]
        - type: box
          dimensions: [0.753, 1.561, 0.03]
        - type: box
          dimensions: [0.753, 0.03, 1.332]
        - type: box
          dimensions: [0.753, 0.03, 1.332]
        - type: box
          dimensions: [0.03, 1.621, 1.332]
      primitive_poses:
        - position: {x: 2.526, y: -0.324, z: 0.44}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.526, y: -0.324, z: 0.878}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.526, y: -0.324, z: 1.317}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.526, y: -1.119, z: 0.666}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.526, y: 0.472, z: 0.666}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.918, y: -0.324, z: 0.666}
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
          dimensions: [0.129, 0.116, 0.114]
      primitive_poses:
        - position: {x: 2.776, y: -0.692, z: 0.512}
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
          dimensions: [0.08, 0.121, 0.216]
      primitive_poses:
        - position: {x: 2.777, y: -0.016, z: 1.001}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
