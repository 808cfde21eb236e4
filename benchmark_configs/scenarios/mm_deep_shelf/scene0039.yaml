name: mm_deep_shelf_0039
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
          dimensions: [0.73, 1.392, 0.03]
        - type: box
          dimensions: [0.73, 1.392, 0.03]
        - type: box
          dimensions: [0.73, 1.392, 0.03]
        - type: box
          dimensions: [0.73, 0.03, 1.237]
        - type: box
          dimensions: [0.73, 0.03, 1.237]
        - type: box
          dimensions: [0.03, 1.452, 1.237]
        - type: box
          dimensions: [0.73, 0.03, 0.839]
      primitive_poses:
        - position: {x: 2.748, y: 0.057, z: 0.353}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.748, y: 0.057, z: 0.788}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.748, y: 0.057, z: 1.222}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.748, y: -0.654, z: 0.619}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.748, y: 0.768, z: 0.619}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 3.128, y: 0.057, z: 0.619}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.748, y: 0.057, z: 0.788}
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
          dimensions: [0.146, 0.175, 0.216]
      primitive_poses:
        - position: {x: 3.009, y: -0.105, z: 0.476}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
