name: mm_deep_shelf_0046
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
          dimensions: [0.725, 1.631, 0.03]
        - type: box
          dimensions: [0.725, 1.631, 0.03]
        - type: box
          dimensions: [0.725, 1.631, 0.03]
        - type: box
          dimensions: [0.725, 0.03, 1.34]
        - type: box
          dimensions: [0.725, 0.03, 1.34]
        - type: box
          dimensions: [0.03, 1.691, 1.34]
      primitive_poses:
        - position: {x: 2.101, y: 0.516, z: 0.45}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.101, y: 0.516, z: 0.887}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.101, y: 0.516, z: 1.325}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.101, y: -0.314, z: 0.67}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.101, y: 1.346, z: 0.67}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.478, y: 0.516, z: 0.67}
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
          dimensions: [0.153, 0.105, 0.156]
      primitive_poses:
        - position: {x: 2.378, y: 0.945, z: 0.98}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
