name: mm_deep_shelf_0005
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
          dimensions: [0.779, 1.605, 0.03]
        - type: box
          dimensions: [0.779, 1.605, 0.03]
        - type: box
          dimensions: [0.779, 1.605, 0.03]
        - type: box
          dimensions: [0.779, 0.03, 1.256]
        - type: box
          dimensions: [0.779, 0.03, 1.256]
        - type: box
          dimensions: [0.03, 1.665, 1.256]
      primitive_poses:
        - position: {x: 2.485, y: -0.484, z: 0.382}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.485, y: -0.484, z: 0.812}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.485, y: -0.484, z: 1.241}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.485, y: -1.301, z: 0.628}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.485, y: 0.334, z: 0.628}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.89, y: -0.484, z: 0.628}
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
          dimensions: [0.113, 0.087, 0.136]
      primitive_poses:
        - position: {x: 2.781, y: -1.123, z: 0.465}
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
          dimensions: [0.156, 0.094, 0.13]
      primitive_poses:
        - position: {x: 2.772, y: -1.025, z: 0.892}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
