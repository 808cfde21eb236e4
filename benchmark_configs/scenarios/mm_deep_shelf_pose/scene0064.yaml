name: mm_deep_shelf_0064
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
          dimensions: [0.642, 1.348, 0.03]
        - type: box
          dimensions: [0.642, 1.348, 0.03]
        - type: box
          dimensions: [0.642, 1.348, 0.03]
        - type: box
          dimensions: [0.642, 0.03, 1.367]
        - type: box
          dimensions: [0.642, 0.03, 1.367]
        - type: box
          dimensions: [0.03, 1.408, 1.367]
      primitive_poses:
        - position: {x: 1.957, y: -0.204, z: 0.473}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 1.957, y: -0.204, z: 0.912}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 1.957, y: -0.204, z: 1.352}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 1.957, y: -0.893, z: 0.684}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 1.957, y: 0.485, z: 0.684}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.293, y: -0.204, z: 0.684}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
