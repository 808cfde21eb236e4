name: mm_deep_shelf_0014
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
          dimensions: [0.79, 1.227, 0.03]
        - type: box
          dimensions: [0.79, 1.227, 0.03]
        - type: box
          dimensions: [0.79, 1.227, 0.03]
        - type: box
          dimensions: [0.79, 0.03, 1.212]
        - type: box
          dimensions: [0.79, 0.03, 1.212]
        - type: box
          dimensions: [0.03, 1.287, 1.212]
      primitive_poses:
        - position: {x: 2.553, y: 0.715, z: 0.398}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.553, y: 0.715, z: 0.797}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.553, y: 0.715, z: 1.197}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.553, y: 0.086, z: 0.606}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.553, y: 1.343, z: 0.606}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.962, y: 0.715, z: 0.606}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
