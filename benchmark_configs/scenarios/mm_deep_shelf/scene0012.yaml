name: mm_deep_shelf_0012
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
          dimensions: [0.716, 1.357, 0.03]
        - type: box
          dimensions: [0.716, 1.357, 0.03]
        - type: box
          dimensions: [0.716, 1.357, 0.03]
        - type: box
          dimensions: [0.716, 1.357, 0.03]
        - type: box
          dimensions: [0.716, 0.03, 1.668]
        - type: box
          dimensions: [0.716, 0.03, 1.668]
        - type: box
          dimensions: [0.03, 1.417, 1.668]
      primitive_poses:
        - position: {x: 2.183, y: -0.606, z: 0.486}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.183, y: -0.606, z: 0.875}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.183, y: -0.606, z: 1.264}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.183, y: -0.606, z: 1.653}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.183, y: -1.299, z: 0.834}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.183, y: 0.088, z: 0.834}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.556, y: -0.606, z: 0.834}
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
          dimensions: [0.083, 0.173, 0.184]
      primitive_poses:
        - position: {x: 2.452, y: -0.469, z: 0.982}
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
          dimensions: [0.142, 0.141, 0.156]
      primitive_poses:
        - position: {x: 2.418, y: -0.599, z: 1.357}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
