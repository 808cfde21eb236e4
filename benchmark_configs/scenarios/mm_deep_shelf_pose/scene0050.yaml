name: mm_deep_shelf_0050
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
          dimensions: [0.681, 1.375, 0.03]
        - type: box
          dimensions: [0.681, 1.375, 0.03]
        - type: box
          dimensions: [0.681, 1.375, 0.03]
        - type: box
          dimensions: [0.681, 0.03, 1.288]
        - type: box
          dimensions: [0.681, 0.03, 1.288]
        - type: box
          dimensions: [0.03, 1.435, 1.288]
      primitive_poses:
        - position: {x: 1.943, y: 0.281, z: 0.506}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 1.943, y: 0.281, z: 0.889}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 1.943, y: 0.281, z: 1.273}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 1.943, y: -0.421, z: 0.644}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 1.943, y: 0.983, z: 0.644}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.299, y: 0.281, z: 0.644}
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
          dimensions: [0.188, 0.154, 0.112]
      primitive_poses:
        - position: {x: 2.158, y: 0.339, z: 0.577}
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
          dimensions: [0.17, 0.182, 0.184]
      primitive_poses:
        - position: {x: 2.165, y: 0.555, z: 0.996}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
