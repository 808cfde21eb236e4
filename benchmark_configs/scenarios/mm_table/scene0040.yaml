name: mm_table_0040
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
          dimensions: [1.52, 0.715, 0.04]
        - type: box
          dimensions: [0.05, 0.05, 0.746]
        - type: box
          dimensions: [0.05, 0.05, 0.746]
        - type: box
          dimensions: [0.05, 0.05, 0.746]
        - type: box
          dimensions: [0.05, 0.05, 0.746]
      primitive_poses:
        - position: {x: -0.045, y: 0.299, z: 0.766}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.755, y: -0.009, z: 0.373}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.665, y: -0.009, z: 0.373}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.755, y: 0.606, z: 0.373}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.665, y: 0.606, z: 0.373}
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
          dimensions: [0.065, 0.071, 0.096]
      primitive_poses:
        - position: {x: 0.229, y: 0.4, z: 0.834}
          orientation: {x: 0.0, y: 0.0, z: 0.5658798411304852, w: 0.8244877230148044}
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
          dimensions: [0.073, 0.103, 0.053]
      primitive_poses:
        - position: {x: -0.465, y: 0.321, z: 0.813}
          orientation: {x: 0.0, y: 0.0, z: 0.12467473338522769, w: 0.992197667229329}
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
          dimensions: [0.06, 0.1, 0.106]
      primitive_poses:
        - position: {x: -0.649, y: 0.542, z: 0.839}
          orientation: {x: 0.0, y: 0.0, z: 0.6027954345859846, w: 0.7978957726685196}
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
          dimensions: [0.178, 0.035]
      primitive_poses:
        - position: {x: 0.6, y: 0.134, z: 0.875}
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
        - type: cylinder
          dimensions: [0.112, 0.034]
      primitive_poses:
        - position: {x: 0.305, y: 0.158, z: 0.842}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
