name: mm_deep_shelf_0053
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
          dimensions: [0.693, 1.44, 0.03]
        - type: box
          dimensions: [0.693, 1.44, 0.03]
        - type: box
          dimensions: [0.693, 1.44, 0.03]
        - type: box
          dimensions: [0.693, 1.44, 0.03]
        - type: box
          dimensions: [0.693, 0.03, 1.663]
        - type: box
          dimensions: [0.693, 0.03, 1.663]
        - type: box
          dimensions: [0.03, 1.5, 1.663]
        - type: box
          dimensions: [0.693, 0.03, 1.134]
      primitive_poses:
        - position: {x: 2.497, y: 0.407, z: 0.483}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.497, y: 0.407, z: 0.871}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.497, y: 0.407, z: 1.259}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.497, y: 0.407, z: 1.648}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.497, y: -0.328, z: 0.831}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.497, y: 1.142, z: 0.831}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.858, y: 0.407, z: 0.831}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.497, y: 0.407, z: 1.065}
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
          dimensions: [0.162, 0.194, 0.125]
      primitive_poses:
        - position: {x: 2.739, y: 0.594, z: 0.56}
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
          dimensions: [0.14, 0.146, 0.193]
      primitive_poses:
        - position: {x: 2.72, y: 0.174, z: 0.983}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
