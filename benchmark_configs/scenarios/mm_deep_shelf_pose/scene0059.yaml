name: mm_deep_shelf_0059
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
          dimensions: [0.657, 1.408, 0.03]
        - type: box
          dimensions: [0.657, 1.408, 0.03]
        - type: box
          dimensions: [0.657, 1.408, 0.03]
        - type: box
          dimensions: [0.657, 1.408, 0.03]
        - type: box
          dimensions: [0.657, 0.03, 1.579]
        - type: box
          dimensions: [0.657, 0.03, 1.579]
        - type: box
          dimensions: [0.03, 1.468, 1.579]
        - type: box
          dimensions: [0.657, 0.03, 1.126]
      primitive_poses:
        - position: {x: 2.118, y: 0.992, z: 0.408}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.118, y: 0.992, z: 0.794}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.118, y: 0.992, z: 1.179}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.118, y: 0.992, z: 1.564}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.118, y: 0.273, z: 0.79}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.118, y: 1.711, z: 0.79}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.462, y: 0.992, z: 0.79}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.118, y: 0.992, z: 0.986}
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
          dimensions: [0.111, 0.144, 0.088]
      primitive_poses:
        - position: {x: 2.382, y: 0.821, z: 0.467}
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
          dimensions: [0.098, 0.189, 0.17]
      primitive_poses:
        - position: {x: 2.322, y: 0.46, z: 0.894}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: shelf_item_2
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.082, 0.182, 0.222]
      primitive_poses:
        - position: {x: 2.319, y: 1.157, z: 1.305}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
