name: mm_warehouse_0088
fixed_frame_transforms:
  []
robot_state:
  joint_state:
    name: []
    position: []
world:
  collision_objects:
    - id: shelf_a
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [2.773, 0.471, 0.03]
        - type: box
          dimensions: [2.773, 0.471, 0.03]
        - type: box
          dimensions: [2.773, 0.471, 0.03]
        - type: box
          dimensions: [2.773, 0.471, 0.03]
        - type: box
          dimensions: [0.03, 0.471, 1.603]
        - type: box
          dimensions: [0.03, 0.471, 1.603]
        - type: box
          dimensions: [2.833, 0.03, 1.603]
        - type: box
          dimensions: [0.03, 0.471, 1.253]
        - type: box
          dimensions: [0.03, 0.471, 1.253]
      primitive_poses:
        - position: {x: -0.372, y: 1.23, z: 0.305}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.372, y: 1.23, z: 0.733}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.372, y: 1.23, z: 1.16}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.372, y: 1.23, z: 1.588}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 1.029, y: 1.23, z: 0.801}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -1.774, y: 1.23, z: 0.801}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.372, y: 1.481, z: 0.801}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.09, y: 1.23, z: 0.946}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.834, y: 1.23, z: 0.946}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: shelf_a_item_0
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.1, 0.099, 0.222]
      primitive_poses:
        - position: {x: 0.439, y: 1.374, z: 0.431}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: shelf_a_item_1
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.108, 0.171, 0.165]
      primitive_poses:
        - position: {x: -0.657, y: 1.358, z: 0.403}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: shelf_a_item_2
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.184, 0.141, 0.248]
      primitive_poses:
        - position: {x: -0.655, y: 1.324, z: 0.872}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: shelf_a_item_3
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.125, 0.12, 0.224]
      primitive_poses:
        - position: {x: 0.514, y: 1.405, z: 1.287}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: shelf_a_item_4
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.123, 0.138, 0.13]
      primitive_poses:
        - position: {x: -0.608, y: 1.338, z: 1.24}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: shelf_b
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [2.773, 0.471, 0.03]
        - type: box
          dimensions: [2.773, 0.471, 0.03]
        - type: box
          dimensions: [2.773, 0.471, 0.03]
        - type: box
          dimensions: [2.773, 0.471, 0.03]
        - type: box
          dimensions: [0.03, 0.471, 1.603]
        - type: box
          dimensions: [0.03, 0.471, 1.603]
        - type: box
          dimensions: [2.833, 0.03, 1.603]
        - type: box
          dimensions: [0.03, 0.471, 1.253]
        - type: box
          dimensions: [0.03, 0.471, 1.253]
      primitive_poses:
        - position: {x: -0.372, y: -1.23, z: 0.305}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.372, y: -1.23, z: 0.733}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.372, y: -1.23, z: 1.16}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.372, y: -1.23, z: 1.588}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -1.774, y: -1.23, z: 0.801}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 1.029, y: -1.23, z: 0.801}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.372, y: -1.481, z: 0.801}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.834, y: -1.23, z: 0.946}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.09, y: -1.23, z: 0.946}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: shelf_b_item_0
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.156, 0.113, 0.225]
      primitive_poses:
        - position: {x: -1.443, y: -1.399, z: 0.433}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: shelf_b_item_1
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.126, 0.149, 0.112]
      primitive_poses:
        - position: {x: -0.492, y: -1.316, z: 0.804}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: shelf_b_item_2
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.098, 0.181, 0.166]
      primitive_poses:
        - position: {x: 0.512, y: -1.278, z: 1.258}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: table
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.8, 0.8, 0.04]
        - type: box
          dimensions: [0.05, 0.05, 0.68]
        - type: box
          dimensions: [0.05, 0.05, 0.68]
        - type: box
          dimensions: [0.05, 0.05, 0.68]
        - type: box
          dimensions: [0.05, 0.05, 0.68]
      primitive_poses:
        - position: {x: 2.3, y: -0.287, z: 0.7}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 1.95, y: -0.637, z: 0.34}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.65, y: -0.637, z: 0.34}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 1.95, y: 0.063, z: 0.34}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.65, y: 0.063, z: 0.34}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: back_wall
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.2, 6.0, 2.0]
      primitive_poses:
        - position: {x: 4.0, y: 0.0, z: 1.0}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
