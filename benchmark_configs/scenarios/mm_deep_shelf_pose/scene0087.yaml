name: mm_deep_shelf_0087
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
          dimensions: [0.74, 1.443, 0.03]
        - type: box
          dimensions: [0.74, 1.443, 0.03]
        - type: box
          dimensions: [0.74, 1.443, 0.03]
        - type: box
          dimensions: [0.74, 1.443, 0.03]
        - type: box
          dimensions: [0.74, 0.03, 1.54]
        - type: box
          dimensions: [0.74, 0.03, 1.54]
        - type: box
          dimensions: [0.03, 1.503, 1.54]
      primitive_poses:
        - position: {x: 2.264, y: -0.386, z: 0.381}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.264, y: -0.386, z: 0.763}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.264, y: -0.386, z: 1.144}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.264, y: -0.386, z: 1.525}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.264, y: -1.122, z: 0.77}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.264, y: 0.351, z: 0.77}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.649, y: -0.386, z: 0.77}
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
          dimensions: [0.146, 0.185, 0.185]
      primitive_poses:
        - position: {x: 2.527, y: -0.947, z: 0.489}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
