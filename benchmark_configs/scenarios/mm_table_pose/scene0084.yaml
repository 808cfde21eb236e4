name: mm_table_0084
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
          dimensions: [1.459, 0.958, 0.04]
        - type: box
          dimensions: [0.05, 0.05, 0.686]
        - type: box
          dimensions: [0.05, 0.05, 0.686]
        - type: box
          dimensions: [0.05, 0.05, 0.686]
        - type: box
          dimensions: [0.05, 0.05, 0.686]
      primitive_poses:
        - position: {x: -0.094, y: -0.287, z: 0.706}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.773, y: -0.717, z: 0.343}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.585, y: -0.717, z: 0.343}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.773, y: 0.142, z: 0.343}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.585, y: 0.142, z: 0.343}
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
          dimensions: [0.097, 0.068, 0.095]
      primitive_poses:
        - position: {x: -0.229, y: -0.25, z: 0.773}
          orientation: {x: 0.0, y: 0.0, z: -0.3653418384829706, w: 0.9308734291265828}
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
          dimensions: [0.217, 0.032]
      primitive_poses:
        - position: {x: 0.514, y: -0.513, z: 0.835}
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
          dimensions: [0.053, 0.115, 0.144]
      primitive_poses:
        - position: {x: 0.295, y: -0.241, z: 0.798}
          orientation: {x: 0.0, y: 0.0, z: 0.5408942926372025, w: 0.8410905802542913}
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
          dimensions: [0.065, 0.094, 0.12]
      primitive_poses:
        - position: {x: 0.544, y: -0.532, z: 0.786}
          orientation: {x: 0.0, y: 0.0, z: -0.25369661925756887, w: 0.9672838390965085}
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
          dimensions: [0.115, 0.099, 0.141]
      primitive_poses:
        - position: {x: -0.362, y: -0.617, z: 0.796}
          orientation: {x: 0.0, y: 0.0, z: -0.5867180279040328, w: 0.8097913038137682}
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
          dimensions: [0.071, 0.088, 0.14]
      primitive_poses:
        - position: {x: 0.538, y: -0.011, z: 0.795}
          orientation: {x: 0.0, y: 0.0, z: 0.6657511235911424, w: 0.7461738681012163}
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
          dimensions: [0.083, 0.04]
      primitive_poses:
        - position: {x: 0.43, y: -0.359, z: 0.768}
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
        - type: box
          dimensions: [0.097, 0.098, 0.091]
      primitive_poses:
        - position: {x: -0.514, y: -0.467, z: 0.771}
          orientation: {x: 0.0, y: 0.0, z: 0.48424496706701164, w: 0.8749324613193117}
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
          dimensions: [0.089, 0.072, 0.093]
      primitive_poses:
        - position: {x: 0.397, y: -0.198, z: 0.772}
          orientation: {x: 0.0, y: 0.0, z: 0.39906783855055955, w: 0.9169214035208167}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
