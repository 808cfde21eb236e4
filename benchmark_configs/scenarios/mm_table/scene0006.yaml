name: mm_table_0006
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
          dimensions: [1.617, 0.723, 0.04]
        - type: box
          dimensions: [0.05, 0.05, 0.744]
        - type: box
          dimensions: [0.05, 0.05, 0.744]
        - type: box
          dimensions: [0.05, 0.05, 0.744]
        - type: box
          dimensions: [0.05, 0.05, 0.744]
      primitive_poses:
        - position: {x: -0.166, y: 0.021, z: 0.764}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.925, y: -0.29, z: 0.372}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.592, y: -0.29, z: 0.372}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.925, y: 0.333, z: 0.372}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.592, y: 0.333, z: 0.372}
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
          dimensions: [0.071, 0.048]
      primitive_poses:
        - position: {x: -0.038, y: -0.194, z: 0.82}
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
          dimensions: [0.078, 0.074, 0.107]
      primitive_poses:
        - position: {x: 0.056, y: -0.105, z: 0.837}
          orientation: {x: 0.0, y: 0.0, z: -0.5111308683176451, w: 0.8595029002003718}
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
          dimensions: [0.089, 0.026]
      primitive_poses:
        - position: {x: -0.201, y: 0.157, z: 0.829}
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
          dimensions: [0.113, 0.082, 0.162]
      primitive_poses:
        - position: {x: 0.527, y: -0.174, z: 0.864}
          orientation: {x: 0.0, y: 0.0, z: -0.6264574797948055, w: 0.7794555959188059}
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
        - type: cylinder
          dimensions: [0.216, 0.043]
      primitive_poses:
        - position: {x: -0.509, y: 0.3, z: 0.892}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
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
          dimensions: [0.195, 0.04]
      primitive_poses:
        - position: {x: 0.268, y: 0.07, z: 0.882}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
