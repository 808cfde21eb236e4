name: panda_cage_0096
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
          dimensions: [0.1, 0.1, 0.143]
      primitive_poses:
        - position: {x: 0.54, y: -0.171, z: 0.071}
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
          dimensions: [0.342, 0.492, 0.02]
        - type: box
          dimensions: [0.342, 0.492, 0.02]
        - type: box
          dimensions: [0.02, 0.492, 0.369]
        - type: box
          dimensions: [0.322, 0.02, 0.369]
        - type: box
          dimensions: [0.322, 0.02, 0.369]
        - type: box
          dimensions: [0.02, 0.05, 0.369]
        - type: box
          dimensions: [0.02, 0.085, 0.369]
        - type: box
          dimensions: [0.02, 0.317, 0.09]
        - type: box
          dimensions: [0.02, 0.317, 0.047]
      primitive_poses:
        - position: {x: 0.54, y: -0.171, z: 0.153}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.54, y: -0.171, z: 0.542}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.701, y: -0.171, z: 0.348}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.53, y: -0.407, z: 0.348}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.53, y: 0.064, z: 0.348}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.379, y: -0.372, z: 0.348}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.379, y: 0.012, z: 0.348}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.379, y: -0.189, z: 0.208}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.379, y: -0.189, z: 0.508}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
