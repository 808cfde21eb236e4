name: mm_deep_shelf_0085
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
          dimensions: [0.662, 1.506, 0.03]
        - type: box
          dimensions: [0.662, 1.506, 0.03]
        - type: box
          dimensions: [0.662, 1.506, 0.03]
        - type: box
          dimensions: [0.662, 0.03, 1.348]
        - type: box
          dimensions: [0.662, 0.03, 1.348]
        - type: box
          dimensions: [0.03, 1.566, 1.348]
      primitive_poses:
        - position: {x: 2.685, y: -0.751, z: 0.463}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.685, y: -0.751, z: 0.898}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.685, y: -0.751, z: 1.333}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.685, y: -1.519, z: 0.674}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.685, y: 0.017, z: 0.674}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 3.031, y: -0.751, z: 0.674}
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
          dimensions: [0.11, 0.089, 0.112]
      primitive_poses:
        - position: {x: 2.927, y: -0.993, z: 0.534}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
