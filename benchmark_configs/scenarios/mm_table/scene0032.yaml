name: mm_table_0032
fixed_frame_transforms:
  []
robot_state:
  joint_state:
    name: []
    position: []
world:
  collision_objects:
    - id: table
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [1.337, 0.72, 0.04]
        - type: box
          dimensions: [0.05, 0.05, 0.741]
        - type: box
          dimensions: [0.05, 0.05, 0.741]
        - type: box
          dimensions: [0.05, 0.05, 0.741]
        - type: box
          dimensions: [0.05, 0.05, 0.741]
      primitive_poses:
        - position: {x: -0.044, y: -0.025, z: 0.761}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.663, y: -0.335, z: 0.371}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.575, y: -0.335, z: 0.371}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.663, y: 0.285, z: 0.371}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.575, y: 0.285, z: 0.371}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: clutter_0
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: cylinder
          dimensions: [0.098, 0.031]
      primitive_poses:
        - position: {x: -0.093, y: -0.181, z: 0.83}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: clutter_1
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.119, 0.089, 0.056]
      primitive_poses:
        - position: {x: 0.019, y: -0.127, z: 0.809}
          orientation: {x: 0.0, y: 0.0, z: 0.057967486802534995, w: 0.9983184714677966}
      meshes:
        []
      mesh_poses:
        []
    - id: clutter_2
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: cylinder
          dimensions: [0.136, 0.027]
      primitive_poses:
        - position: {x: -0.373, y: -0.087, z: 0.849}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: clutter_3
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: cylinder
          dimensions: [0.208, 0.036]
      primitive_poses:
        - position: {x: 0.237, y: 0.016, z: 0.885}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: clutter_4
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.097, 0.11, 0.071]
      primitive_poses:
        - position: {x: -0.065, y: 0.011, z: 0.817}
          orientation: {x: 0.0, y: 0.0, z: 0.17755360703182166, w: 0.9841111302236092}
      meshes:
        []
      mesh_poses:
        []
    - id: clutter_5
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: cylinder
          dimensions: [0.147, 0.045]
      primitive_poses:
        - position: {x: 0.011, y: 0.107, z: 0.855}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: clutter_6
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.055, 0.085, 0.13]
      primitive_poses:
        - position: {x: 0.435, y: 0.207, z: 0.846}
          orientation: {x: 0.0, y: 0.0, z: 0.4004427711888383, w: 0.9163217704510811}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
