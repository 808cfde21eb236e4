name: mm_deep_shelf_0034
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
          dimensions: [0.65, 1.515, 0.03]
        - type: box
          dimensions: [0.65, 1.515, 0.03]
        - type: box
          dimensions: [0.65, 1.515, 0.03]
        - type: box
          dimensions: [0.65, 0.03, 1.412]
        - type: box
          dimensions: [0.65, 0.03, 1.412]
        - type: box
          dimensions: [0.03, 1.575, 1.412]
        - type: box
          dimensions: [0.65, 0.03, 0.872]
      primitive_poses:
        - position: {x: 2.662, y: -0.966, z: 0.496}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.662, y: -0.966, z: 0.947}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.662, y: -0.966, z: 1.397}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.662, y: -1.738, z: 0.706}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.662, y: -0.193, z: 0.706}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 3.001, y: -0.966, z: 0.706}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.662, y: -0.966, z: 0.947}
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
          dimensions: [0.187, 0.135, 0.147]
      primitive_poses:
        - position: {x: 2.87, y: -1.539, z: 0.584}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
