name: mm_deep_shelf_0088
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
          dimensions: [0.701, 1.541, 0.03]
        - type: box
          dimensions: [0.701, 1.541, 0.03]
        - type: box
          dimensions: [0.701, 1.541, 0.03]
        - type: box
          dimensions: [0.701, 1.541, 0.03]
        - type: box
          dimensions: [0.701, 0.03, 1.728]
        - type: box
          dimensions: [0.701, 0.03, 1.728]
        - type: box
          dimensions: [0.03, 1.601, 1.728]
      primitive_poses:
        - position: {x: 2.055, y: 0.256, z: 0.432}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.055, y: 0.256, z: 0.859}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.055, y: 0.256, z: 1.286}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.055, y: 0.256, z: 1.713}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.055, y: -0.529, z: 0.864}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.055, y: 1.042, z: 0.864}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.42, y: 0.256, z: 0.864}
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
          dimensions: [0.19, 0.183, 0.232]
      primitive_poses:
        - position: {x: 2.294, y: 0.734, z: 0.563}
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
          dimensions: [0.102, 0.188, 0.131]
      primitive_poses:
        - position: {x: 2.281, y: -0.193, z: 1.367}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
