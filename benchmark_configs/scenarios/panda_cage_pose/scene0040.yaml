name: panda_cage_0040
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
          dimensions: [0.1, 0.1, 0.25]
      primitive_poses:
        - position: {x: 0.559, y: 0.213, z: 0.125}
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
          dimensions: [0.344, 0.392, 0.02]
        - type: box
          dimensions: [0.344, 0.392, 0.02]
        - type: box
          dimensions: [0.02, 0.392, 0.28]
        - type: box
          dimensions: [0.324, 0.02, 0.28]
        - type: box
          dimensions: [0.324, 0.02, 0.28]
        - type: box
          dimensions: [0.02, 0.059, 0.28]
        - type: box
          dimensions: [0.02, 0.033, 0.28]
        - type: box
          dimensions: [0.02, 0.26, 0.032]
        - type: box
          dimensions: [0.02, 0.26, 0.034]
      primitive_poses:
        - position: {x: 0.559, y: 0.213, z: 0.26}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.559, y: 0.213, z: 0.559}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.721, y: 0.213, z: 0.41}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.549, y: 0.027, z: 0.41}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.549, y: 0.399, z: 0.41}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.397, y: 0.066, z: 0.41}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.397, y: 0.372, z: 0.41}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.397, y: 0.226, z: 0.286}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.397, y: 0.226, z: 0.533}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
