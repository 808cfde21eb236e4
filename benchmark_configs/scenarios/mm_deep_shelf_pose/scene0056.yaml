name: mm_deep_shelf_0056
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
          dimensions: [0.769, 1.513, 0.03]
        - type: box
          dimensions: [0.769, 1.513, 0.03]
        - type: box
          dimensions: [0.769, 1.513, 0.03]
        - type: box
          dimensions: [0.769, 0.03, 1.318]
        - type: box
          dimensions: [0.769, 0.03, 1.318]
        - type: box
          dimensions: [0.03, 1.573, 1.318]
      primitive_poses:
        - position: {x: 2.296, y: 0.855, z: 0.502}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.296, y: 0.855, z: 0.902}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.296, y: 0.855, z: 1.303}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.296, y: 0.084, z: 0.659}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.296, y: 1.627, z: 0.659}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.696, y: 0.855, z: 0.659}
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
          dimensions: [0.154, 0.107, 0.148]
      primitive_poses:
        - position: {x: 2.583, y: 0.597, z: 0.991}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
