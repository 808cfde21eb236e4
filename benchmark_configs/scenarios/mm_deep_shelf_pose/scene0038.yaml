name: mm_deep_shelf_0038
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
          dimensions: [0.614, 1.57, 0.03]
        - type: box
          dimensions: [0.614, 1.57, 0.03]
        - type: box
          dimensions: [0.614, 1.57, 0.03]
        - type: box
          dimensions: [0.614, 0.03, 1.287]
        - type: box
          dimensions: [0.614, 0.03, 1.287]
        - type: box
          dimensions: [0.03, 1.63, 1.287]
      primitive_poses:
        - position: {x: 2.454, y: 0.62, z: 0.381}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.454, y: 0.62, z: 0.826}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.454, y: 0.62, z: 1.272}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.454, y: -0.18, z: 0.643}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.454, y: 1.42, z: 0.643}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.776, y: 0.62, z: 0.643}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
