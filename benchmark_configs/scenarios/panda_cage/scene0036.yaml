name: panda_cage_0036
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
          dimensions: [0.1, 0.1, 0.227]
      primitive_poses:
        - position: {x: 0.515, y: -0.149, z: 0.113}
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
          dimensions: [0.419, 0.457, 0.02]
        - type: box
          dimensions: [0.419, 0.457, 0.02]
        - type: box
          dimensions: [0.02, 0.457, 0.337]
        - type: box
          dimensions: [0.399, 0.02, 0.337]
        - type: box
          dimensions: [0.399, 0.02, 0.337]
        - type: box
          dimensions: [0.02, 0.038, 0.337]
        - type: box
          dimensions: [0.02, 0.074, 0.337]
        - type: box
          dimensions: [0.02, 0.306, 0.028]
        - type: box
          dimensions: [0.02, 0.306, 0.035]
      primitive_poses:
        - position: {x: 0.515, y: -0.149, z: 0.237}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.515, y: -0.149, z: 0.594}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.714, y: -0.149, z: 0.415}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.505, y: -0.367, z: 0.415}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.505, y: 0.07, z: 0.415}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.316, y: -0.339, z: 0.415}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.316, y: 0.023, z: 0.415}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.316, y: -0.167, z: 0.26}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.316, y: -0.167, z: 0.566}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
