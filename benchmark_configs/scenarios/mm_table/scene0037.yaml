name: mm_table_0037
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
          dimensions: [1.295, 0.983, 0.04]
        - type: box
          dimensions: [0.05, 0.05, 0.688]
        - type: box
          dimensions: [0.05, 0.05, 0.688]
        - type: box
          dimensions: [0.05, 0.05, 0.688]
        - type: box
          dimensions: [0.05, 0.05, 0.688]
      primitive_poses:
        - position: {x: 0.236, y: -0.007, z: 0.708}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.361, y: -0.449, z: 0.344}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.833, y: -0.449, z: 0.344}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.361, y: 0.434, z: 0.344}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.833, y: 0.434, z: 0.344}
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
          dimensions: [0.076, 0.049]
      primitive_poses:
        - position: {x: -0.056, y: -0.247, z: 0.766}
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
          dimensions: [0.195, 0.034]
      primitive_poses:
        - position: {x: 0.738, y: 0.248, z: 0.826}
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
          dimensions: [0.054, 0.107, 0.07]
      primitive_poses:
        - position: {x: 0.098, y: -0.401, z: 0.763}
          orientation: {x: 0.0, y: 0.0, z: -0.17656940728882045, w: 0.9842881917455246}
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
          dimensions: [0.153, 0.028]
      primitive_poses:
        - position: {x: 0.261, y: -0.123, z: 0.805}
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
          dimensions: [0.226, 0.03]
      primitive_poses:
        - position: {x: 0.15, y: -0.265, z: 0.841}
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
        - type: box
          dimensions: [0.073, 0.06, 0.19]
      primitive_poses:
        - position: {x: -0.081, y: 0.043, z: 0.823}
          orientation: {x: 0.0, y: 0.0, z: 0.6954169800098072, w: 0.7186064457782433}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
