name: mm_deep_shelf_0013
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
          dimensions: [0.686, 1.415, 0.03]
        - type: box
          dimensions: [0.686, 1.415, 0.03]
        - type: box
          dimensions: [0.686, 1.415, 0.03]
        - type: box
          dimensions: [0.686, 0.03, 1.227]
        - type: box
          dimensions: [0.686, 0.03, 1.227]
        - type: box
          dimensions: [0.03, 1.475, 1.227]
        - type: box
          dimensions: [0.686, 0.03, 0.784]
      primitive_poses:
        - position: {x: 2.092, y: 0.137, z: 0.398}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.092, y: 0.137, z: 0.805}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.092, y: 0.137, z: 1.212}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.092, y: -0.585, z: 0.613}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.092, y: 0.86, z: 0.613}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.45, y: 0.137, z: 0.613}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.092, y: 0.137, z: 0.805}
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
          dimensions: [0.186, 0.138, 0.08]
      primitive_poses:
        - position: {x: 2.314, y: 0.74, z: 0.453}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
