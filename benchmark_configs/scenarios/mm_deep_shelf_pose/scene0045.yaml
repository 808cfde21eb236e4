name: mm_deep_shelf_0045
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
          dimensions: [0.766, 1.764, 0.03]
        - type: box
          dimensions: [0.766, 1.764, 0.03]
        - type: box
          dimensions: [0.766, 1.764, 0.03]
        - type: box
          dimensions: [0.766, 0.03, 1.364]
        - type: box
          dimensions: [0.766, 0.03, 1.364]
        - type: box
          dimensions: [0.03, 1.824, 1.364]
      primitive_poses:
        - position: {x: 2.269, y: -0.96, z: 0.459}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.269, y: -0.96, z: 0.904}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.269, y: -0.96, z: 1.349}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.269, y: -1.857, z: 0.682}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.269, y: -0.063, z: 0.682}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.667, y: -0.96, z: 0.682}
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
          dimensions: [0.088, 0.189, 0.101]
      primitive_poses:
        - position: {x: 2.547, y: -1.177, z: 0.525}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
