name: mm_deep_shelf_0010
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
          dimensions: [0.684, 1.489, 0.03]
        - type: box
          dimensions: [0.684, 1.489, 0.03]
        - type: box
          dimensions: [0.684, 1.489, 0.03]
        - type: box
          dimensions: [0.684, 0.03, 1.277]
        - type: box
          dimensions: [0.684, 0.03, 1.277]
        - type: box
          dimensions: [0.03, 1.549, 1.277]
        - type: box
          dimensions: [0.684, 0.03, 0.808]
      primitive_poses:
        - position: {x: 2.507, y: -0.333, z: 0.424}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.507, y: -0.333, z: 0.843}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.507, y: -0.333, z: 1.262}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.507, y: -1.092, z: 0.639}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.507, y: 0.427, z: 0.639}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.864, y: -0.333, z: 0.639}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.507, y: -0.333, z: 0.843}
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
          dimensions: [0.151, 0.162, 0.167]
      primitive_poses:
        - position: {x: 2.728, y: 0.144, z: 0.523}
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
          dimensions: [0.133, 0.182, 0.187]
      primitive_poses:
        - position: {x: 2.769, y: -0.749, z: 0.952}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
