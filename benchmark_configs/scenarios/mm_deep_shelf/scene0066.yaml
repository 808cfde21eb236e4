name: mm_deep_shelf_0066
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
          dimensions: [0.691, 1.461, 0.03]
        - type: box
          dimensions: [0.691, 1.461, 0.03]
        - type: box
          dimensions: [0.691, 1.461, 0.03]
        - type: box
          dimensions: [0.691, 0.03, 1.209]
        - type: box
          dimensions: [0.691, 0.03, 1.209]
        - type: box
          dimensions: [0.03, 1.521, 1.209]
        - type: box
          dimensions: [0.691, 0.03, 0.743]
      primitive_poses:
        - position: {x: 2.288, y: -0.233, z: 0.421}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.288, y: -0.233, z: 0.808}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.288, y: -0.233, z: 1.194}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.288, y: -0.978, z: 0.604}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.288, y: 0.512, z: 0.604}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.649, y: -0.233, z: 0.604}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.288, y: -0.233, z: 0.808}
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
          dimensions: [0.132, 0.158, 0.193]
      primitive_poses:
        - position: {x: 2.538, y: -0.337, z: 0.919}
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
          dimensions: [0.091, 0.115, 0.089]
      primitive_poses:
        - position: {x: 2.582, y: 0.29, z: 0.867}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
