name: mm_deep_shelf_0015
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
          dimensions: [0.613, 1.266, 0.03]
        - type: box
          dimensions: [0.613, 1.266, 0.03]
        - type: box
          dimensions: [0.613, 1.266, 0.03]
        - type: box
          dimensions: [0.613, 0.03, 1.268]
        - type: box
          dimensions: [0.613, 0.03, 1.268]
        - type: box
          dimensions: [0.03, 1.326, 1.268]
      primitive_poses:
        - position: {x: 2.347, y: 0.971, z: 0.379}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.347, y: 0.971, z: 0.816}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.347, y: 0.971, z: 1.253}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.347, y: 0.323, z: 0.634}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.347, y: 1.62, z: 0.634}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.668, y: 0.971, z: 0.634}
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
          dimensions: [0.191, 0.124, 0.207]
      primitive_poses:
        - position: {x: 2.533, y: 0.714, z: 0.934}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
