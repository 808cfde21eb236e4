name: mm_warehouse_0100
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
          dimensions: [3.044, 0.559, 0.03]
        - type: box
          dimensions: [3.044, 0.559, 0.03]
        - type: box
          dimensions: [3.044, 0.559, 0.03]
        - type: box
          dimensions: [3.044, 0.559, 0.03]
        - type: box
          dimensions: [0.03, 0.559, 1.485]
        - type: box
          dimensions: [0.03, 0.559, 1.485]
        - type: box
          dimensions: [3.104, 0.03, 1.485]
        - type: box
          dimensions: [0.03, 0.559, 1.167]
        - type: box
          dimensions: [0.03, 0.559, 1.167]
      primitive_poses:
        - position: {x: -0.259, y: 1.328, z: 0.273}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.259, y: 1.328, z: 0.672}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.259, y: 1.328, z: 1.071}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.259, y: 1.328, z: 1.47}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 1.277, y: 1.328, z: 0.742}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -1.796, y: 1.328, z: 0.742}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.259, y: 1.623, z: 0.742}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.248, y: 1.328, z: 0.872}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.767, y: 1.328, z: 0.872}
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
          dimensions: [0.178, 0.174, 0.149]
      primitive_poses:
        - position: {x: 1.006, y: 1.402, z: 0.363}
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
          dimensions: [0.102, 0.166, 0.109]
      primitive_poses:
        - position: {x: -0.155, y: 1.418, z: 0.343}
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
          dimensions: [0.096, 0.168, 0.222]
      primitive_poses:
        - position: {x: -1.06, y: 1.508, z: 0.399}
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
          dimensions: [0.084, 0.094, 0.227]
      primitive_poses:
        - position: {x: -0.324, y: 1.449, z: 0.801}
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
          dimensions: [0.159, 0.081, 0.085]
      primitive_poses:
        - position: {x: -1.01, y: 1.435, z: 0.73}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: shelf_a_item_5
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.16, 0.144, 0.158]
      primitive_poses:
        - position: {x: 0.746, y: 1.348, z: 1.165}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: shelf_a_item_6
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.179, 0.169, 0.154]
      primitive_poses:
        - position: {x: -0.514, y: 1.439, z: 1.163}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: shelf_a_item_7
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.185, 0.197, 0.215]
      primitive_poses:
        - position: {x: -1.261, y: 1.406, z: 1.193}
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
          dimensions: [3.044, 0.559, 0.03]
        - type: box
          dimensions: [3.044, 0.559, 0.03]
        - type: box
          dimensions: [3.044, 0.559, 0.03]
        - type: box
          dimensions: [3.044, 0.559, 0.03]
        - type: box
          dimensions: [0.03, 0.559, 1.485]
        - type: box
          dimensions: [0.03, 0.559, 1.485]
        - type: box
          dimensions: [3.104, 0.03, 1.485]
        - type: box
          dimensions: [0.03, 0.559, 1.167]
        - type: box
          dimensions: [0.03, 0.559, 1.167]
      primitive_poses:
        - position: {x: -0.259, y: -1.328, z: 0.273}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.259, y: -1.328, z: 0.672}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.259, y: -1.328, z: 1.071}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.259, y: -1.328, z: 1.47}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -1.796, y: -1.328, z: 0.742}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 1.277, y: -1.328, z: 0.742}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.259, y: -1.623, z: 0.742}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.767, y: -1.328, z: 0.872}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.248, y: -1.328, z: 0.872}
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
          dimensions: [0.184, 0.102, 0.121]
      primitive_poses:
        - position: {x: 0.731, y: -1.329, z: 0.349}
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
          dimensions: [0.17, 0.148, 0.089]
      primitive_poses:
        - position: {x: 0.363, y: -1.383, z: 1.13}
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
          dimensions: [0.05, 0.05, 0.667]
        - type: box
          dimensions: [0.05, 0.05, 0.667]
        - type: box
          dimensions: [0.05, 0.05, 0.667]
        - type: box
          dimensions: [0.05, 0.05, 0.667]
      primitive_poses:
        - position: {x: 2.796, y: -0.335, z: 0.687}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.446, y: -0.685, z: 0.333}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 3.146, y: -0.685, z: 0.333}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.446, y: 0.015, z: 0.333}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 3.146, y: 0.015, z: 0.333}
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
        - position: {x: 4.496, y: 0.0, z: 1.0}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
