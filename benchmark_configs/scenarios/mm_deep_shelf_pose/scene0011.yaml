name: mm_deep_shelf_0011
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
          dimensions: [0.717, 1.25, 0.03]
        - type: box
          dimensions: [0.717, 1.25, 0.03]
        - type: box
          dimensions: [0.717, 1.25, 0.03]
        - type: box
          dimensions: [0.717, 0.03, 1.31]
        - type: box
          dimensions: [0.717, 0.03, 1.31]
        - type: box
          dimensions: [0.03, 1.31, 1.31]
        - type: box
          dimensions: [0.717, 0.03, 0.838]
      primitive_poses:
        - position: {x: 2.144, y: 0.703, z: 0.426}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.144, y: 0.703, z: 0.861}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.144, y: 0.703, z: 1.295}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.144, y: 0.062, z: 0.655}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.144, y: 1.343, z: 0.655}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.517, y: 0.703, z: 0.655}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.144, y: 0.703, z: 0.861}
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
          dimensions: [0.121, 0.133, 0.091]
      primitive_poses:
        - position: {x: 2.429, y: 0.281, z: 0.921}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
