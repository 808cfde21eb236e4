name: mm_deep_shelf_0089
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
          dimensions: [0.616, 1.378, 0.03]
        - type: box
          dimensions: [0.616, 1.378, 0.03]
        - type: box
          dimensions: [0.616, 1.378, 0.03]
        - type: box
          dimensions: [0.616, 1.378, 0.03]
        - type: box
          dimensions: [0.616, 0.03, 1.776]
        - type: box
          dimensions: [0.616, 0.03, 1.776]
        - type: box
          dimensions: [0.03, 1.438, 1.776]
      primitive_poses:
        - position: {x: 2.034, y: 0.644, z: 0.545}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.034, y: 0.644, z: 0.95}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.034, y: 0.644, z: 1.356}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.034, y: 0.644, z: 1.761}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.034, y: -0.06, z: 0.888}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.034, y: 1.348, z: 0.888}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.357, y: 0.644, z: 0.888}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
