name: mm_deep_shelf_0058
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
          dimensions: [0.796, 1.467, 0.03]
        - type: box
          dimensions: [0.796, 1.467, 0.03]
        - type: box
          dimensions: [0.796, 1.467, 0.03]
        - type: box
          dimensions: [0.796, 0.03, 1.368]
        - type: box
          dimensions: [0.796, 0.03, 1.368]
        - type: box
          dimensions: [0.03, 1.527, 1.368]
        - type: box
          dimensions: [0.796, 0.03, 0.831]
      primitive_poses:
        - position: {x: 2.317, y: 0.207, z: 0.492}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.317, y: 0.207, z: 0.923}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.317, y: 0.207, z: 1.353}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.317, y: -0.542, z: 0.684}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.317, y: 0.955, z: 0.684}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.73, y: 0.207, z: 0.684}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.317, y: 0.207, z: 0.923}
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
          dimensions: [0.141, 0.163, 0.245]
      primitive_poses:
        - position: {x: 2.607, y: -0.405, z: 1.06}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
