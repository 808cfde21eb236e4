name: mm_deep_shelf_0028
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
          dimensions: [0.654, 1.56, 0.03]
        - type: box
          dimensions: [0.654, 1.56, 0.03]
        - type: box
          dimensions: [0.654, 1.56, 0.03]
        - type: box
          dimensions: [0.654, 1.56, 0.03]
        - type: box
          dimensions: [0.654, 0.03, 1.862]
        - type: box
          dimensions: [0.654, 0.03, 1.862]
        - type: box
          dimensions: [0.03, 1.62, 1.862]
      primitive_poses:
        - position: {x: 2.608, y: 0.005, z: 0.547}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.608, y: 0.005, z: 0.981}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.608, y: 0.005, z: 1.414}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.608, y: 0.005, z: 1.847}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.608, y: -0.79, z: 0.931}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.608, y: 0.799, z: 0.931}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.95, y: 0.005, z: 0.931}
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
          dimensions: [0.094, 0.096, 0.233]
      primitive_poses:
        - position: {x: 2.87, y: 0.482, z: 0.679}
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
          dimensions: [0.108, 0.104, 0.102]
      primitive_poses:
        - position: {x: 2.844, y: -0.29, z: 1.046}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: shelf_item_2
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.149, 0.094, 0.164]
      primitive_poses:
        - position: {x: 2.86, y: -0.692, z: 1.511}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
