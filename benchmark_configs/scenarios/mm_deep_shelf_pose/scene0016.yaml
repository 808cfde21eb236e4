name: mm_deep_shelf_0016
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
          dimensions: [0.714, 1.798, 0.03]
        - type: box
          dimensions: [0.714, 1.798, 0.03]
        - type: box
          dimensions: [0.714, 1.798, 0.03]
        - type: box
          dimensions: [0.714, 1.798, 0.03]
        - type: box
          dimensions: [0.714, 0.03, 1.777]
        - type: box
          dimensions: [0.714, 0.03, 1.777]
        - type: box
          dimensions: [0.03, 1.858, 1.777]
      primitive_poses:
        - position: {x: 2.067, y: -0.873, z: 0.395}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.067, y: -0.873, z: 0.851}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.067, y: -0.873, z: 1.307}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.067, y: -0.873, z: 1.762}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.067, y: -1.787, z: 0.889}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.067, y: 0.041, z: 0.889}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.439, y: -0.873, z: 0.889}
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
          dimensions: [0.157, 0.155, 0.161]
      primitive_poses:
        - position: {x: 2.327, y: -0.944, z: 0.946}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
