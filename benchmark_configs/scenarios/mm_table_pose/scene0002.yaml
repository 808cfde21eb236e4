name: mm_table_0002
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
          dimensions: [1.743, 0.948, 0.04]
        - type: box
          dimensions: [0.05, 0.05, 0.744]
        - type: box
          dimensions: [0.05, 0.05, 0.744]
        - type: box
          dimensions: [0.05, 0.05, 0.744]
        - type: box
          dimensions: [0.05, 0.05, 0.744]
      primitive_poses:
        - position: {x: -0.003, y: -0.281, z: 0.764}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.824, y: -0.705, z: 0.372}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.819, y: -0.705, z: 0.372}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.824, y: 0.143, z: 0.372}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.819, y: 0.143, z: 0.372}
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
        - type: box
          dimensions: [0.1, 0.098, 0.139]
      primitive_poses:
        - position: {x: 0.653, y: -0.507, z: 0.854}
          orientation: {x: 0.0, y: 0.0, z: -0.5484420995964142, w: 0.8361885334003791}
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
        - type: cylinder
          dimensions: [0.135, 0.04]
      primitive_poses:
        - position: {x: 0.297, y: -0.404, z: 0.852}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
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
          dimensions: [0.08, 0.033]
      primitive_poses:
        - position: {x: -0.666, y: -0.574, z: 0.824}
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
        - type: box
          dimensions: [0.075, 0.08, 0.161]
      primitive_poses:
        - position: {x: -0.701, y: -0.653, z: 0.865}
          orientation: {x: 0.0, y: 0.0, z: 0.10679594301412187, w: 0.9942809595661201}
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
          dimensions: [0.116, 0.051, 0.068]
      primitive_poses:
        - position: {x: 0.582, y: -0.599, z: 0.818}
          orientation: {x: 0.0, y: 0.0, z: -0.24643492329232836, w: 0.9691593411724948}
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
        - type: box
          dimensions: [0.116, 0.111, 0.155]
      primitive_poses:
        - position: {x: -0.761, y: 0.02, z: 0.862}
          orientation: {x: 0.0, y: 0.0, z: -0.5983979127032941, w: 0.801199062700613}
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
        - type: cylinder
          dimensions: [0.137, 0.035]
      primitive_poses:
        - position: {x: 0.742, y: -0.131, z: 0.853}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: clutter_7
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: cylinder
          dimensions: [0.136, 0.031]
      primitive_poses:
        - position: {x: 0.169, y: -0.503, z: 0.852}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
