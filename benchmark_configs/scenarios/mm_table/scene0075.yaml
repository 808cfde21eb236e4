name: mm_table_0075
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
          dimensions: [1.429, 0.934, 0.04]
        - type: box
          dimensions: [0.05, 0.05, 0.732]
        - type: box
          dimensions: [0.05, 0.05, 0.732]
        - type: box
          dimensions: [0.05, 0.05, 0.732]
        - type: box
          dimensions: [0.05, 0.05, 0.732]
      primitive_poses:
        - position: {x: 0.064, y: -0.072, z: 0.752}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.6, y: -0.489, z: 0.366}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.729, y: -0.489, z: 0.366}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.6, y: 0.345, z: 0.366}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.729, y: 0.345, z: 0.366}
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
          dimensions: [0.081, 0.038]
      primitive_poses:
        - position: {x: -0.454, y: 0.031, z: 0.813}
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
          dimensions: [0.089, 0.097, 0.064]
      primitive_poses:
        - position: {x: 0.347, y: -0.182, z: 0.804}
          orientation: {x: 0.0, y: 0.0, z: -0.4009008819996285, w: 0.9161214345336103}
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
          dimensions: [0.11, 0.098, 0.165]
      primitive_poses:
        - position: {x: 0.196, y: 0.06, z: 0.855}
          orientation: {x: 0.0, y: 0.0, z: 0.0928659984620937, w: 0.9956786159849162}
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
          dimensions: [0.059, 0.061, 0.164]
      primitive_poses:
        - position: {x: -0.444, y: 0.109, z: 0.855}
          orientation: {x: 0.0, y: 0.0, z: 0.5781830329180971, w: 0.8159070905719784}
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
          dimensions: [0.081, 0.106, 0.102]
      primitive_poses:
        - position: {x: -0.501, y: 0.195, z: 0.823}
          orientation: {x: 0.0, y: 0.0, z: -0.3723130485585238, w: 0.9281072103335144}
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
          dimensions: [0.125, 0.026]
      primitive_poses:
        - position: {x: -0.434, y: 0.303, z: 0.835}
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
          dimensions: [0.085, 0.077, 0.056]
      primitive_poses:
        - position: {x: 0.001, y: -0.082, z: 0.8}
          orientation: {x: 0.0, y: 0.0, z: 0.04448531459994692, w: 0.9990100383804678}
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
          dimensions: [0.085, 0.072, 0.13]
      primitive_poses:
        - position: {x: -0.261, y: 0.276, z: 0.837}
          orientation: {x: 0.0, y: 0.0, z: -0.24595031283756816, w: 0.9692824374840918}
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
          dimensions: [0.108, 0.052, 0.135]
      primitive_poses:
        - position: {x: -0.163, y: -0.405, z: 0.84}
          orientation: {x: 0.0, y: 0.0, z: 0.43226223951274684, w: 0.901747944988745}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
