name: mm_deep_shelf_0054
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
          dimensions: [0.65, 1.38, 0.03]
        - type: box
          dimensions: [0.65, 1.38, 0.03]
        - type: box
          dimensions: [0.65, 1.38, 0.03]
        - type: box
          dimensions: [0.65, 1.38, 0.03]
        - type: box
          dimensions: [0.65, 0.03, 1.638]
        - type: box
          dimensions: [0.65, 0.03, 1.638]
        - type: box
          dimensions: [0.03, 1.44, 1.638]
      primitive_poses:
        - position: {x: 2.394, y: 0.173, z: 0.455}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.394, y: 0.173, z: 0.845}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.394, y: 0.173, z: 1.234}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.394, y: 0.173, z: 1.623}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.394, y: -0.532, z: 0.819}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.394, y: 0.878, z: 0.819}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.734, y: 0.173, z: 0.819}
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
          dimensions: [0.099, 0.084, 0.095]
      primitive_poses:
        - position: {x: 2.642, y: 0.017, z: 0.518}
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
          dimensions: [0.134, 0.113, 0.172]
      primitive_poses:
        - position: {x: 2.634, y: -0.099, z: 0.946}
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
          dimensions: [0.154, 0.166, 0.219]
      primitive_poses:
        - position: {x: 2.626, y: -0.359, z: 1.358}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
