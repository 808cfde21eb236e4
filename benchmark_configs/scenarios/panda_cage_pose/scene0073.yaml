name: panda_cage_0073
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
          dimensions: [0.1, 0.1, 0.195]
      primitive_poses:
        - position: {x: 0.558, y: 0.238, z: 0.097}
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
          dimensions: [0.403, 0.349, 0.02]
        - type: box
          dimensions: [0.403, 0.349, 0.02]
        - type: box
          dimensions: [0.02, 0.349, 0.319]
        - type: box
          dimensions: [0.383, 0.02, 0.319]
        - type: box
          dimensions: [0.383, 0.02, 0.319]
        - type: box
          dimensions: [0.02, 0.031, 0.319]
        - type: box
          dimensions: [0.02, 0.022, 0.319]
        - type: box
          dimensions: [0.02, 0.256, 0.041]
        - type: box
          dimensions: [0.02, 0.256, 0.054]
      primitive_poses:
        - position: {x: 0.558, y: 0.238, z: 0.205}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.558, y: 0.238, z: 0.543}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.75, y: 0.238, z: 0.374}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.548, y: 0.074, z: 0.374}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.548, y: 0.403, z: 0.374}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.367, y: 0.099, z: 0.374}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.367, y: 0.381, z: 0.374}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.367, y: 0.243, z: 0.235}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.367, y: 0.243, z: 0.506}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
