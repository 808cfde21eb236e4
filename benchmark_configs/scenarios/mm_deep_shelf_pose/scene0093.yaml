name: mm_deep_shelf_0093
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
          dimensions: [0.766, 1.659, 0.03]
        - type: box
          dimensions: [0.766, 1.659, 0.03]
        - type: box
          dimensions: [0.766, 1.659, 0.03]
        - type: box
          dimensions: [0.766, 0.03, 1.209]
        - type: box
          dimensions: [0.766, 0.03, 1.209]
        - type: box
          dimensions: [0.03, 1.719, 1.209]
      primitive_poses:
        - position: {x: 2.028, y: -0.076, z: 0.423}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.028, y: -0.076, z: 0.808}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.028, y: -0.076, z: 1.194}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.028, y: -0.921, z: 0.605}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.028, y: 0.768, z: 0.605}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.426, y: -0.076, z: 0.605}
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
          dimensions: [0.152, 0.098, 0.207]
      primitive_poses:
        - position: {x: 2.302, y: -0.066, z: 0.927}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
