name: mm_table_0053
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
          dimensions: [1.732, 0.726, 0.04]
        - type: box
          dimensions: [0.05, 0.05, 0.746]
        - type: box
          dimensions: [0.05, 0.05, 0.746]
        - type: box
          dimensions: [0.05, 0.05, 0.746]
        - type: box
          dimensions: [0.05, 0.05, 0.746]
      primitive_poses:
        - position: {x: -0.058, y: 0.04, z: 0.766}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.874, y: -0.273, z: 0.373}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.758, y: -0.273, z: 0.373}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.874, y: 0.353, z: 0.373}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.758, y: 0.353, z: 0.373}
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
          dimensions: [0.082, 0.036]
      primitive_poses:
        - position: {x: -0.383, y: 0.211, z: 0.827}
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
        - type: cylinder
          dimensions: [0.198, 0.042]
      primitive_poses:
        - position: {x: -0.339, y: -0.23, z: 0.885}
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
        - type: box
          dimensions: [0.086, 0.102, 0.087]
      primitive_poses:
        - position: {x: 0.162, y: -0.099, z: 0.829}
          orientation: {x: 0.0, y: 0.0, z: 0.6484145542913943, w: 0.7612874396593526}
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
          dimensions: [0.181, 0.027]
      primitive_poses:
        - position: {x: 0.629, y: 0.021, z: 0.877}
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
          dimensions: [0.09, 0.06, 0.192]
      primitive_poses:
        - position: {x: 0.085, y: -0.021, z: 0.882}
          orientation: {x: 0.0, y: 0.0, z: 0.43856383319624626, w: 0.8987000412886466}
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
          dimensions: [0.206, 0.041]
      primitive_poses:
        - position: {x: 0.635, y: 0.197, z: 0.889}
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
          dimensions: [0.114, 0.059, 0.116]
      primitive_poses:
        - position: {x: 0.218, y: -0.011, z: 0.844}
          orientation: {x: 0.0, y: 0.0, z: -0.6556174166971402, w: 0.7550932412115529}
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
        - type: box
          dimensions: [0.053, 0.069, 0.068]
      primitive_poses:
        - position: {x: 0.501, y: 0.075, z: 0.82}
          orientation: {x: 0.0, y: 0.0, z: -0.5362601367629563, w: 0.8440527624023131}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
