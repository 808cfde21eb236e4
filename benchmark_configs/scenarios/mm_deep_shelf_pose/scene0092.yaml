name: mm_deep_shelf_0092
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
          dimensions: [0.768, 1.399, 0.03]
        - type: box
          dimensions: [0.768, 1.399, 0.03]
        - type: box
          dimensions: [0.768, 1.399, 0.03]
        - type: box
          dimensions: [0.768, 0.03, 1.222]
        - type: box
          dimensions: [0.768, 0.03, 1.222]
        - type: box
          dimensions: [0.03, 1.459, 1.222]
        - type: box
          dimensions: [0.768, 0.03, 0.732]
      primitive_poses:
        - position: {x: 2.255, y: 0.925, z: 0.445}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.255, y: 0.925, z: 0.826}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.255, y: 0.925, z: 1.207}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.255, y: 0.211, z: 0.611}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.255, y: 1.64, z: 0.611}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.654, y: 0.925, z: 0.611}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.255, y: 0.925, z: 0.826}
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
          dimensions: [0.158, 0.179, 0.112]
      primitive_poses:
        - position: {x: 2.549, y: 0.65, z: 0.516}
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
          dimensions: [0.147, 0.087, 0.102]
      primitive_poses:
        - position: {x: 2.553, y: 0.424, z: 0.892}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
