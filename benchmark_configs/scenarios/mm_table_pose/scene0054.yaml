name: mm_table_0054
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
          dimensions: [1.662, 0.983, 0.04]
        - type: box
          dimensions: [0.05, 0.05, 0.689]
        - type: box
          dimensions: [0.05, 0.05, 0.689]
        - type: box
          dimensions: [0.05, 0.05, 0.689]
        - type: box
          dimensions: [0.05, 0.05, 0.689]
      primitive_poses:
        - position: {x: 0.031, y: 0.164, z: 0.709}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.75, y: -0.277, z: 0.345}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.812, y: -0.277, z: 0.345}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.75, y: 0.606, z: 0.345}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.812, y: 0.606, z: 0.345}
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
          dimensions: [0.099, 0.054, 0.125]
      primitive_poses:
        - position: {x: 0.142, y: -0.145, z: 0.792}
          orientation: {x: 0.0, y: 0.0, z: 0.3917197754633762, w: 0.9200845708471163}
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
          dimensions: [0.114, 0.077, 0.193]
      primitive_poses:
        - position: {x: 0.243, y: 0.397, z: 0.826}
          orientation: {x: 0.0, y: 0.0, z: 0.3760224889996384, w: 0.9266105372628334}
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
          dimensions: [0.213, 0.031]
      primitive_poses:
        - position: {x: 0.509, y: 0.485, z: 0.836}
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
          dimensions: [0.179, 0.042]
      primitive_poses:
        - position: {x: 0.314, y: -0.181, z: 0.819}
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
          dimensions: [0.056, 0.056, 0.131]
      primitive_poses:
        - position: {x: -0.521, y: -0.171, z: 0.795}
          orientation: {x: 0.0, y: 0.0, z: -0.3875754427123008, w: 0.9218379880469041}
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
          dimensions: [0.065, 0.028]
      primitive_poses:
        - position: {x: 0.634, y: 0.117, z: 0.762}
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
        - type: cylinder
          dimensions: [0.089, 0.028]
      primitive_poses:
        - position: {x: 0.584, y: -0.163, z: 0.774}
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
          dimensions: [0.176, 0.045]
      primitive_poses:
        - position: {x: 0.727, y: -0.086, z: 0.817}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
