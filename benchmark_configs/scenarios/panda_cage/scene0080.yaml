name: panda_cage_0080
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
          dimensions: [0.1, 0.1, 0.248]
      primitive_poses:
        - position: {x: 0.604, y: 0.175, z: 0.124}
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
          dimensions: [0.402, 0.415, 0.02]
        - type: box
          dimensions: [0.402, 0.415, 0.02]
        - type: box
          dimensions: [0.02, 0.415, 0.322]
        - type: box
          dimensions: [0.382, 0.02, 0.322]
        - type: box
          dimensions: [0.382, 0.02, 0.322]
        - type: box
          dimensions: [0.02, 0.034, 0.322]
        - type: box
          dimensions: [0.02, 0.023, 0.322]
        - type: box
          dimensions: [0.02, 0.318, 0.028]
        - type: box
          dimensions: [0.02, 0.318, 0.054]
      primitive_poses:
        - position: {x: 0.604, y: 0.175, z: 0.258}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.604, y: 0.175, z: 0.6}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.795, y: 0.175, z: 0.429}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.594, y: -0.023, z: 0.429}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.594, y: 0.372, z: 0.429}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.413, y: 0.004, z: 0.429}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.413, y: 0.35, z: 0.429}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.413, y: 0.18, z: 0.281}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.413, y: 0.18, z: 0.563}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
