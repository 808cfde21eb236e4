name: mm_deep_shelf_0031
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
          dimensions: [0.64, 1.371, 0.03]
        - type: box
          dimensions: [0.64, 1.371, 0.03]
        - type: box
          dimensions: [0.64, 1.371, 0.03]
        - type: box
          dimensions: [0.64, 0.03, 1.201]
        - type: box
          dimensions: [0.64, 0.03, 1.201]
        - type: box
          dimensions: [0.03, 1.431, 1.201]
        - type: box
          dimensions: [0.64, 0.03, 0.792]
      primitive_poses:
        - position: {x: 2.156, y: -0.112, z: 0.364}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.156, y: -0.112, z: 0.775}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.156, y: -0.112, z: 1.186}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.156, y: -0.813, z: 0.601}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.156, y: 0.588, z: 0.601}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.491, y: -0.112, z: 0.601}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.156, y: -0.112, z: 0.775}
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
          dimensions: [0.165, 0.168, 0.188]
      primitive_poses:
        - position: {x: 2.381, y: -0.44, z: 0.473}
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
          dimensions: [0.118, 0.094, 0.141]
      primitive_poses:
        - position: {x: 2.392, y: 0.127, z: 0.449}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
