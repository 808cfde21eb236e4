name: mm_deep_shelf_0022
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
          dimensions: [0.65, 1.669, 0.03]
        - type: box
          dimensions: [0.65, 1.669, 0.03]
        - type: box
          dimensions: [0.65, 1.669, 0.03]
        - type: box
          dimensions: [0.65, 1.669, 0.03]
        - type: box
          dimensions: [0.65, 0.03, 1.818]
        - type: box
          dimensions: [0.65, 0.03, 1.818]
        - type: box
          dimensions: [0.03, 1.729, 1.818]
      primitive_poses:
        - position: {x: 2.422, y: -0.34, z: 0.548}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.422, y: -0.34, z: 0.966}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.422, y: -0.34, z: 1.384}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.422, y: -0.34, z: 1.803}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.422, y: -1.19, z: 0.909}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.422, y: 0.51, z: 0.909}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.762, y: -0.34, z: 0.909}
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
          dimensions: [0.089, 0.192, 0.081]
      primitive_poses:
        - position: {x: 2.671, y: 0.244, z: 0.603}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
