name: mm_deep_shelf_0001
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
          dimensions: [0.771, 1.329, 0.03]
        - type: box
          dimensions: [0.771, 1.329, 0.03]
        - type: box
          dimensions: [0.771, 1.329, 0.03]
        - type: box
          dimensions: [0.771, 0.03, 1.292]
        - type: box
          dimensions: [0.771, 0.03, 1.292]
        - type: box
          dimensions: [0.03, 1.389, 1.292]
        - type: box
          dimensions: [0.771, 0.03, 0.81]
      primitive_poses:
        - position: {x: 2.588, y: -0.065, z: 0.437}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.588, y: -0.065, z: 0.857}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.588, y: -0.065, z: 1.277}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.588, y: -0.744, z: 0.646}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.588, y: 0.614, z: 0.646}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.989, y: -0.065, z: 0.646}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.588, y: -0.065, z: 0.857}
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
          dimensions: [0.187, 0.092, 0.236]
      primitive_poses:
        - position: {x: 2.862, y: -0.433, z: 0.99}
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
          dimensions: [0.184, 0.192, 0.228]
      primitive_poses:
        - position: {x: 2.878, y: 0.114, z: 0.986}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
