name: panda_cage_0004
fixed_frame_transforms:
  []
robot_state:
  joint_state:
    name: []
    position: []
world:
  collision_objects:
    - id: robot_table
      header: {frame_id: panda_link0}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [1.4, 1.4, 0.04]
      primitive_poses:
        - position: {x: 0.3, y: 0.0, z: -0.021}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: cage_stand
      header: {frame_id: panda_link0}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.1, 0.1, 0.186]
      primitive_poses:
        - position: {x: 0.598, y: -0.149, z: 0.093}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: cage
      header: {frame_id: panda_link0}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.377, 0.453, 0.02]
        - type: box
          dimensions: [0.377, 0.453, 0.02]
        - type: box
          dimensions: [0.02, 0.453, 0.301]
        - type: box
          dimensions: [0.357, 0.02, 0.301]
        - type: box
          dimensions: [0.357, 0.02, 0.301]
        - type: box
          dimensions: [0.02, 0.041, 0.301]
        - type: box
          dimensions: [0.02, 0.068, 0.301]
        - type: box
          dimensions: [0.02, 0.304, 0.02]
        - type: box
          dimensions: [0.02, 0.304, 0.021]
      primitive_poses:
        - position: {x: 0.598, y: -0.149, z: 0.196}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.598, y: -0.149, z: 0.517}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.777, y: -0.149, z: 0.356}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.588, y: -0.366, z: 0.356}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.588, y: 0.067, z: 0.356}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.419, y: -0.336, z: 0.356}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.419, y: 0.023, z: 0.356}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.419, y: -0.163, z: 0.216}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.419, y: -0.163, z: 0.496}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
