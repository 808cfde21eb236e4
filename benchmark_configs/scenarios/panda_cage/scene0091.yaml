name: panda_cage_0091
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
          dimensions: [0.1, 0.1, 0.212]
      primitive_poses:
        - position: {x: 0.541, y: -0.185, z: 0.106}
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
          dimensions: [0.379, 0.415, 0.02]
        - type: box
          dimensions: [0.379, 0.415, 0.02]
        - type: box
          dimensions: [0.02, 0.415, 0.323]
        - type: box
          dimensions: [0.359, 0.02, 0.323]
        - type: box
          dimensions: [0.359, 0.02, 0.323]
        - type: box
          dimensions: [0.02, 0.034, 0.323]
        - type: box
          dimensions: [0.02, 0.043, 0.323]
        - type: box
          dimensions: [0.02, 0.298, 0.042]
        - type: box
          dimensions: [0.02, 0.298, 0.026]
      primitive_poses:
        - position: {x: 0.541, y: -0.185, z: 0.222}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.541, y: -0.185, z: 0.565}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.721, y: -0.185, z: 0.393}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.531, y: -0.382, z: 0.393}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.531, y: 0.013, z: 0.393}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.362, y: -0.356, z: 0.393}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.362, y: -0.019, z: 0.393}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.362, y: -0.19, z: 0.252}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.362, y: -0.19, z: 0.542}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
