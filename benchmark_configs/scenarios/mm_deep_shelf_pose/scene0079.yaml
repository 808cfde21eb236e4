name: mm_deep_shelf_0079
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
          dimensions: [0.714, 1.621, 0.03]
        - type: box
          dimensions: [0.714, 1.621, 0.03]
        - type: box
          dimensions: [0.714, 1.621, 0.03]
        - type: box
          dimensions: [0.714, 0.03, 1.157]
        - type: box
          dimensions: [0.714, 0.03, 1.157]
        - type: box
          dimensions: [0.03, 1.681, 1.157]
      primitive_poses:
        - position: {x: 2.43, y: -0.847, z: 0.373}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.43, y: -0.847, z: 0.757}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.43, y: -0.847, z: 1.142}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.43, y: -1.673, z: 0.578}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.43, y: -0.021, z: 0.578}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.802, y: -0.847, z: 0.578}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
