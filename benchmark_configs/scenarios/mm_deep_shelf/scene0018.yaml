name: mm_deep_shelf_0018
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
          dimensions: [0.72, 1.667, 0.03]
        - type: box
          dimensions: [0.72, 1.667, 0.03]
        - type: box
          dimensions: [0.72, 1.667, 0.03]
        - type: box
          dimensions: [0.72, 1.667, 0.03]
        - type: box
          dimensions: [0.72, 0.03, 1.724]
        - type: box
          dimensions: [0.72, 0.03, 1.724]
        - type: box
          dimensions: [0.03, 1.727, 1.724]
      primitive_poses:
        - position: {x: 2.227, y: -0.038, z: 0.335}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.227, y: -0.038, z: 0.793}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.227, y: -0.038, z: 1.251}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.227, y: -0.038, z: 1.709}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.227, y: -0.886, z: 0.862}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.227, y: 0.811, z: 0.862}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.602, y: -0.038, z: 0.862}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
