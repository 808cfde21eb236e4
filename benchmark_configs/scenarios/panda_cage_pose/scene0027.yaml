name: panda_cage_0027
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
          dimensions: [0.1, 0.1, 0.144]
      primitive_poses:
        - position: {x: 0.527, y: 0.245, z: 0.072}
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
          dimensions: [0.401, 0.381, 0.02]
        - type: box
          dimensions: [0.401, 0.381, 0.02]
        - type: box
          dimensions: [0.02, 0.381, 0.302]
        - type: box
          dimensions: [0.381, 0.02, 0.302]
        - type: box
          dimensions: [0.381, 0.02, 0.302]
        - type: box
          dimensions: [0.02, 0.064, 0.302]
        - type: box
          dimensions: [0.02, 0.031, 0.302]
        - type: box
          dimensions: [0.02, 0.245, 0.042]
        - type: box
          dimensions: [0.02, 0.245, 0.036]
      primitive_poses:
        - position: {x: 0.527, y: 0.245, z: 0.154}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.527, y: 0.245, z: 0.476}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.717, y: 0.245, z: 0.315}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.517, y: 0.064, z: 0.315}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.517, y: 0.425, z: 0.315}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.336, y: 0.106, z: 0.315}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.336, y: 0.399, z: 0.315}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.336, y: 0.261, z: 0.184}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.336, y: 0.261, z: 0.448}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
