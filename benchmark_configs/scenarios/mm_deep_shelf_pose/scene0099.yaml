name: mm_deep_shelf_0099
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
          dimensions: [0.604, 1.355, 0.03]
        - type: box
          dimensions: [0.604, 1.355, 0.03]
        - type: box
          dimensions: [0.604, 1.355, 0.03]
        - type: box
          dimensions: [0.604, 1.355, 0.03]
        - type: box
          dimensions: [0.604, 0.03, 1.559]
        - type: box
          dimensions: [0.604, 0.03, 1.559]
        - type: box
          dimensions: [0.03, 1.415, 1.559]
      primitive_poses:
        - position: {x: 2.193, y: 0.847, z: 0.345}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.193, y: 0.847, z: 0.745}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.193, y: 0.847, z: 1.144}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.193, y: 0.847, z: 1.544}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.193, y: 0.155, z: 0.78}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.193, y: 1.54, z: 0.78}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.51, y: 0.847, z: 0.78}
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
          dimensions: [0.136, 0.115, 0.123]
      primitive_poses:
        - position: {x: 2.414, y: 1.234, z: 0.421}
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
          dimensions: [0.171, 0.139, 0.22]
      primitive_poses:
        - position: {x: 2.385, y: 0.666, z: 1.269}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
