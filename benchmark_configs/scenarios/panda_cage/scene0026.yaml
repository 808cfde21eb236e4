name: panda_cage_0026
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
          dimensions: [0.1, 0.1, 0.165]
      primitive_poses:
        - position: {x: 0.57, y: -0.229, z: 0.082}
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
          dimensions: [0.362, 0.441, 0.02]
        - type: box
          dimensions: [0.362, 0.441, 0.02]
        - type: box
          dimensions: [0.02, 0.441, 0.365]
        - type: box
          dimensions: [0.342, 0.02, 0.365]
        - type: box
          dimensions: [0.342, 0.02, 0.365]
        - type: box
          dimensions: [0.02, 0.048, 0.365]
        - type: box
          dimensions: [0.02, 0.03, 0.365]
        - type: box
          dimensions: [0.02, 0.322, 0.094]
        - type: box
          dimensions: [0.02, 0.322, 0.041]
      primitive_poses:
        - position: {x: 0.57, y: -0.229, z: 0.175}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.57, y: -0.229, z: 0.56}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.741, y: -0.229, z: 0.367}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.56, y: -0.439, z: 0.367}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.56, y: -0.019, z: 0.367}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.399, y: -0.405, z: 0.367}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.399, y: -0.044, z: 0.367}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.399, y: -0.22, z: 0.231}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.399, y: -0.22, z: 0.529}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
