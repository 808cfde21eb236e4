name: mm_table_0035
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
          dimensions: [1.584, 0.972, 0.04]
        - type: box
          dimensions: [0.05, 0.05, 0.663]
        - type: box
          dimensions: [0.05, 0.05, 0.663]
        - type: box
          dimensions: [0.05, 0.05, 0.663]
        - type: box
          dimensions: [0.05, 0.05, 0.663]
      primitive_poses:
        - position: {x: -0.08, y: -0.125, z: 0.683}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.822, y: -0.561, z: 0.331}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.662, y: -0.561, z: 0.331}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.822, y: 0.311, z: 0.331}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.662, y: 0.311, z: 0.331}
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
          dimensions: [0.182, 0.031]
      primitive_poses:
        - position: {x: -0.295, y: 0.188, z: 0.794}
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
          dimensions: [0.112, 0.102, 0.178]
      primitive_poses:
        - position: {x: 0.43, y: -0.252, z: 0.792}
          orientation: {x: 0.0, y: 0.0, z: 0.46310914792524216, w: 0.8863012564066217}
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
          dimensions: [0.061, 0.069, 0.088]
      primitive_poses:
        - position: {x: 0.182, y: 0.273, z: 0.747}
          orientation: {x: 0.0, y: 0.0, z: -0.053474481923062894, w: 0.9985692163205613}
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
          dimensions: [0.21, 0.025]
      primitive_poses:
        - position: {x: 0.565, y: 0.029, z: 0.808}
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
          dimensions: [0.082, 0.113, 0.116]
      primitive_poses:
        - position: {x: -0.586, y: -0.063, z: 0.761}
          orientation: {x: 0.0, y: 0.0, z: 0.3055347650762173, w: 0.9521809215321533}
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
          dimensions: [0.203, 0.038]
      primitive_poses:
        - position: {x: 0.095, y: -0.29, z: 0.805}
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
          dimensions: [0.108, 0.051, 0.122]
      primitive_poses:
        - position: {x: -0.056, y: 0.281, z: 0.764}
          orientation: {x: 0.0, y: 0.0, z: 0.1127596706562612, w: 0.9936222907491012}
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
          dimensions: [0.119, 0.079, 0.124]
      primitive_poses:
        - position: {x: 0.361, y: 0.056, z: 0.765}
          orientation: {x: 0.0, y: 0.0, z: -0.03399344971195145, w: 0.9994220556785212}
      meshes:
        []
      mesh_poses:
        []
    - id: clutter_8
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.092, 0.064, 0.148]
      primitive_poses:
        - position: {x: 0.181, y: -0.184, z: 0.777}
          orientation: {x: 0.0, y: 0.0, z: 0.629958675267191, w: 0.7766286547994516}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
