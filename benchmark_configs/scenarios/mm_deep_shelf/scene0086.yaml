name: mm_deep_shelf_0086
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
          dimensions: [0.717, 1.333, 0.03]
        - type: box
          dimensions: [0.717, 1.333, 0.03]
        - type: box
          dimensions: [0.717, 1.333, 0.03]
        - type: box
          dimensions: [0.717, 1.333, 0.03]
        - type: box
          dimensions: [0.717, 0.03, 1.828]
        - type: box
          dimensions: [0.717, 0.03, 1.828]
        - type: box
          dimensions: [0.03, 1.393, 1.828]
      primitive_poses:
        - position: {x: 2.746, y: -0.74, z: 0.525}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.746, y: -0.74, z: 0.954}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.746, y: -0.74, z: 1.384}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.746, y: -0.74, z: 1.813}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.746, y: -1.421, z: 0.914}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.746, y: -0.058, z: 0.914}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 3.119, y: -0.74, z: 0.914}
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
          dimensions: [0.19, 0.101, 0.218]
      primitive_poses:
        - position: {x: 2.989, y: -1.139, z: 1.078}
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
          dimensions: [0.175, 0.18, 0.222]
      primitive_poses:
        - position: {x: 3.016, y: -1.295, z: 1.51}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
