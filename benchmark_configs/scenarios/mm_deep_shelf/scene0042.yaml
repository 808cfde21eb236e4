name: mm_deep_shelf_0042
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
          dimensions: [0.756, 1.577, 0.03]
        - type: box
          dimensions: [0.756, 1.577, 0.03]
        - type: box
          dimensions: [0.756, 1.577, 0.03]
        - type: box
          dimensions: [0.756, 1.577, 0.03]
        - type: box
          dimensions: [0.756, 0.03, 1.886]
        - type: box
          dimensions: [0.756, 0.03, 1.886]
        - type: box
          dimensions: [0.03, 1.637, 1.886]
      primitive_poses:
        - position: {x: 2.509, y: -0.251, z: 0.533}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.509, y: -0.251, z: 0.979}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.509, y: -0.251, z: 1.425}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.509, y: -0.251, z: 1.871}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.509, y: -1.055, z: 0.943}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.509, y: 0.552, z: 0.943}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.902, y: -0.251, z: 0.943}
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
          dimensions: [0.174, 0.085, 0.235]
      primitive_poses:
        - position: {x: 2.762, y: -0.977, z: 0.666}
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
          dimensions: [0.168, 0.135, 0.244]
      primitive_poses:
        - position: {x: 2.788, y: -0.034, z: 1.116}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
