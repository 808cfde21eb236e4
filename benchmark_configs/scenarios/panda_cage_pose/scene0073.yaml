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
          dimensions: [0.403, 0.407, 0.02]
        - type: box
          dimensions: [0.403, 0.407, 0.02]
        - type: box
          dimensions: [0.02, 0.407, 0.359]
        - type: box
          dimensions: [0.383, 0.02, 0.359]
        - type: box
          dimensions: [0.383, 0.02, 0.359]
        - type: box
          dimensions: [0.02, 0.036, 0.359]
        - type: box
          dimensions: [0.02, 0.023, 0.359]
        - type: box
          dimensions: [0.02, 0.308, 0.042]
        - type: box
          dimensions: [0.02, 0.308, 0.056]
      primitive_poses:
        - position: {x: 0.558, y: 0.238, z: 0.205}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.558, y: 0.238, z: 0.583}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.75, y: 0.238, z: 0.394}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.548, y: 0.044, z: 0.394}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.548, y: 0.432, z: 0.394}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.367, y: 0.072, z: 0.394}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.367, y: 0.41, z: 0.394}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.367, y: 0.245, z: 0.236}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.367, y: 0.245, z: 0.545}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
