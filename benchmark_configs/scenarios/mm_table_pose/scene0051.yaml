name: mm_table_0051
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
          dimensions: [1.221, 0.91, 0.04]
        - type: box
          dimensions: [0.05, 0.05, 0.67]
        - type: box
          dimensions: [0.05, 0.05, 0.67]
        - type: box
          dimensions: [0.05, 0.05, 0.67]
        - type: box
          dimensions: [0.05, 0.05, 0.67]
      primitive_poses:
        - position: {x: -0.061, y: 0.21, z: 0.69}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.621, y: -0.195, z: 0.335}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.5, y: -0.195, z: 0.335}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.621, y: 0.615, z: 0.335}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.5, y: 0.615, z: 0.335}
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
          dimensions: [0.094, 0.103, 0.117]
      primitive_poses:
        - position: {x: -0.307, y: 0.078, z: 0.769}
          orientation: {x: 0.0, y: 0.0, z: 0.2648033627184314, w: 0.9643024313424761}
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
          dimensions: [0.203, 0.03]
      primitive_poses:
        - position: {x: -0.506, y: 0.132, z: 0.812}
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
          dimensions: [0.075, 0.044]
      primitive_poses:
        - position: {x: -0.354, y: 0.16, z: 0.747}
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
          dimensions: [0.113, 0.06, 0.195]
      primitive_poses:
        - position: {x: -0.29, y: -0.023, z: 0.807}
          orientation: {x: 0.0, y: 0.0, z: -0.24691947213835902, w: 0.9690360025710676}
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
          dimensions: [0.086, 0.046]
      primitive_poses:
        - position: {x: 0.317, y: 0.572, z: 0.753}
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
          dimensions: [0.202, 0.044]
      primitive_poses:
        - position: {x: -0.105, y: 0.202, z: 0.811}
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
          dimensions: [0.089, 0.11, 0.072]
      primitive_poses:
        - position: {x: 0.462, y: -0.111, z: 0.746}
          orientation: {x: 0.0, y: 0.0, z: -0.10679594301412187, w: 0.9942809595661201}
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
          dimensions: [0.103, 0.117, 0.131]
      primitive_poses:
        - position: {x: -0.134, y: 0.098, z: 0.776}
          orientation: {x: 0.0, y: 0.0, z: -0.502510426234963, w: 0.8645711489086111}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
