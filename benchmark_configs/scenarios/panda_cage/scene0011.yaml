name: panda_cage_0011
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
          dimensions: [0.1, 0.1, 0.231]
      primitive_poses:
        - position: {x: 0.589, y: -0.186, z: 0.115}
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
          dimensions: [0.389, 0.441, 0.02]
        - type: box
          dimensions: [0.389, 0.441, 0.02]
        - type: box
          dimensions: [0.02, 0.441, 0.321]
        - type: box
          dimensions: [0.369, 0.02, 0.321]
        - type: box
          dimensions: [0.369, 0.02, 0.321]
        - type: box
          dimensions: [0.02, 0.038, 0.321]
        - type: box
          dimensions: [0.02, 0.028, 0.321]
        - type: box
          dimensions: [0.02, 0.334, 0.036]
        - type: box
          dimensions: [0.02, 0.334, 0.046]
      primitive_poses:
        - position: {x: 0.589, y: -0.186, z: 0.241}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.589, y: -0.186, z: 0.582}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.774, y: -0.186, z: 0.411}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.579, y: -0.397, z: 0.411}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.579, y: 0.024, z: 0.411}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.405, y: -0.367, z: 0.411}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.405, y: 0.0, z: 0.411}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.405, y: -0.181, z: 0.268}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.405, y: -0.181, z: 0.549}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
