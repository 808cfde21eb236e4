name: mm_deep_shelf_0090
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
          dimensions: [0.636, 1.31, 0.03]
        - type: box
          dimensions: [0.636, 1.31, 0.03]
        - type: box
          dimensions: [0.636, 1.31, 0.03]
        - type: box
          dimensions: [0.636, 0.03, 1.33]
        - type: box
          dimensions: [0.636, 0.03, 1.33]
        - type: box
          dimensions: [0.03, 1.37, 1.33]
      primitive_poses:
        - position: {x: 2.265, y: -0.912, z: 0.447}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.265, y: -0.912, z: 0.881}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.265, y: -0.912, z: 1.315}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.265, y: -1.583, z: 0.665}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.265, y: -0.242, z: 0.665}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.598, y: -0.912, z: 0.665}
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
          dimensions: [0.188, 0.155, 0.088]
      primitive_poses:
        - position: {x: 2.461, y: -0.859, z: 0.94}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
