name: mm_deep_shelf_0076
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
          dimensions: [0.687, 1.453, 0.03]
        - type: box
          dimensions: [0.687, 1.453, 0.03]
        - type: box
          dimensions: [0.687, 1.453, 0.03]
        - type: box
          dimensions: [0.687, 0.03, 1.426]
        - type: box
          dimensions: [0.687, 0.03, 1.426]
        - type: box
          dimensions: [0.03, 1.513, 1.426]
      primitive_poses:
        - position: {x: 2.339, y: -0.054, z: 0.571}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.339, y: -0.054, z: 0.991}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.339, y: -0.054, z: 1.411}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.339, y: -0.795, z: 0.713}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.339, y: 0.688, z: 0.713}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.697, y: -0.054, z: 0.713}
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
          dimensions: [0.195, 0.12, 0.104]
      primitive_poses:
        - position: {x: 2.576, y: -0.545, z: 0.638}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
