name: mm_deep_shelf_0069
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
          dimensions: [0.624, 1.63, 0.03]
        - type: box
          dimensions: [0.624, 1.63, 0.03]
        - type: box
          dimensions: [0.624, 1.63, 0.03]
        - type: box
          dimensions: [0.624, 0.03, 1.279]
        - type: box
          dimensions: [0.624, 0.03, 1.279]
        - type: box
          dimensions: [0.03, 1.69, 1.279]
        - type: box
          dimensions: [0.624, 0.03, 0.807]
      primitive_poses:
        - position: {x: 2.567, y: -0.497, z: 0.428}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.567, y: -0.497, z: 0.846}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.567, y: -0.497, z: 1.264}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.567, y: -1.327, z: 0.64}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.567, y: 0.334, z: 0.64}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.894, y: -0.497, z: 0.64}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.567, y: -0.497, z: 0.846}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
