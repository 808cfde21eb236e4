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
          dimensions: [0.377, 0.404, 0.02]
        - type: box
          dimensions: [0.377, 0.404, 0.02]
        - type: box
          dimensions: [0.02, 0.404, 0.261]
        - type: box
          dimensions: [0.357, 0.02, 0.261]
        - type: box
          dimensions: [0.357, 0.02, 0.261]
        - type: box
          dimensions: [0.02, 0.044, 0.261]
        - type: box
          dimensions: [0.02, 0.076, 0.261]
        - type: box
          dimensions: [0.02, 0.244, 0.02]
        - type: box
          dimensions: [0.02, 0.244, 0.003]
      primitive_poses:
        - position: {x: 0.598, y: -0.149, z: 0.196}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.598, y: -0.149, z: 0.477}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.777, y: -0.149, z: 0.336}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.588, y: -0.341, z: 0.336}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.588, y: 0.042, z: 0.336}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.419, y: -0.309, z: 0.336}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.419, y: -0.005, z: 0.336}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.419, y: -0.165, z: 0.216}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.419, y: -0.165, z: 0.465}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
