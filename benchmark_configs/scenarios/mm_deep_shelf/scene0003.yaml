name: mm_deep_shelf_0003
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
          dimensions: [0.691, 1.728, 0.03]
        - type: box
          dimensions: [0.691, 1.728, 0.03]
        - type: box
          dimensions: [0.691, 1.728, 0.03]
        - type: box
          dimensions: [0.691, 0.03, 1.351]
        - type: box
          dimensions: [0.691, 0.03, 1.351]
        - type: box
          dimensions: [0.03, 1.788, 1.351]
      primitive_poses:
        - position: {x: 2.543, y: -0.1, z: 0.559}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.543, y: -0.1, z: 0.948}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.543, y: -0.1, z: 1.336}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.543, y: -0.979, z: 0.676}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.543, y: 0.779, z: 0.676}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.903, y: -0.1, z: 0.676}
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
          dimensions: [0.184, 0.108, 0.121]
      primitive_poses:
        - position: {x: 2.768, y: 0.205, z: 0.635}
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
          dimensions: [0.17, 0.114, 0.121]
      primitive_poses:
        - position: {x: 2.778, y: 0.295, z: 1.023}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
