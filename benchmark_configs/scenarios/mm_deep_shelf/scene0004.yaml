name: mm_deep_shelf_0004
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
          dimensions: [0.785, 1.605, 0.03]
        - type: box
          dimensions: [0.785, 1.605, 0.03]
        - type: box
          dimensions: [0.785, 1.605, 0.03]
        - type: box
          dimensions: [0.785, 0.03, 1.312]
        - type: box
          dimensions: [0.785, 0.03, 1.312]
        - type: box
          dimensions: [0.03, 1.665, 1.312]
      primitive_poses:
        - position: {x: 2.384, y: 0.861, z: 0.399}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.384, y: 0.861, z: 0.848}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.384, y: 0.861, z: 1.297}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.384, y: 0.044, z: 0.656}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.384, y: 1.679, z: 0.656}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.791, y: 0.861, z: 0.656}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
