name: mm_table_0076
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
          dimensions: [1.72, 0.906, 0.04]
        - type: box
          dimensions: [0.05, 0.05, 0.731]
        - type: box
          dimensions: [0.05, 0.05, 0.731]
        - type: box
          dimensions: [0.05, 0.05, 0.731]
        - type: box
          dimensions: [0.05, 0.05, 0.731]
      primitive_poses:
        - position: {x: -0.242, y: 0.077, z: 0.751}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -1.052, y: -0.326, z: 0.366}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.568, y: -0.326, z: 0.366}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -1.052, y: 0.481, z: 0.366}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.568, y: 0.481, z: 0.366}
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
          dimensions: [0.149, 0.034]
      primitive_poses:
        - position: {x: -0.048, y: 0.2, z: 0.846}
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
          dimensions: [0.078, 0.12, 0.094]
      primitive_poses:
        - position: {x: -0.338, y: -0.218, z: 0.818}
          orientation: {x: 0.0, y: 0.0, z: 0.5891447579422695, w: 0.8080275083121519}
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
          dimensions: [0.151, 0.039]
      primitive_poses:
        - position: {x: 0.437, y: -0.146, z: 0.847}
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
          dimensions: [0.098, 0.102, 0.167]
      primitive_poses:
        - position: {x: -0.173, y: 0.272, z: 0.855}
          orientation: {x: 0.0, y: 0.0, z: 0.1390479892238707, w: 0.9902856439900551}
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
          dimensions: [0.103, 0.11, 0.182]
      primitive_poses:
        - position: {x: -0.543, y: 0.445, z: 0.863}
          orientation: {x: 0.0, y: 0.0, z: 0.6783392696451166, w: 0.734748824604252}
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
          dimensions: [0.117, 0.115, 0.139]
      primitive_poses:
        - position: {x: -0.661, y: 0.356, z: 0.841}
          orientation: {x: 0.0, y: 0.0, z: 0.40867333796749145, w: 0.9126807233827766}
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
          dimensions: [0.093, 0.05, 0.139]
      primitive_poses:
        - position: {x: -0.761, y: 0.118, z: 0.841}
          orientation: {x: 0.0, y: 0.0, z: -0.48336979262905105, w: 0.875416268739477}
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
          dimensions: [0.136, 0.032]
      primitive_poses:
        - position: {x: 0.336, y: -0.024, z: 0.839}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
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
          dimensions: [0.06, 0.073, 0.053]
      primitive_poses:
        - position: {x: -0.027, y: 0.219, z: 0.798}
          orientation: {x: 0.0, y: 0.0, z: -0.35648218799712905, w: 0.9343021190390074}
      meshes:
        []
      mesh_poses:
        []
    - id: clutter_9
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.079, 0.071, 0.077]
      primitive_poses:
        - position: {x: -0.13, y: 0.215, z: 0.81}
          orientation: {x: 0.0, y: 0.0, z: -0.24643492329232836, w: 0.9691593411724948}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
