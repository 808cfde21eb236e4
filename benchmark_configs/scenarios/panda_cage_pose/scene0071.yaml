name: panda_cage_0071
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
          dimensions: [0.1, 0.1, 0.147]
      primitive_poses:
        - position: {x: 0.57, y: 0.151, z: 0.073}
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
          dimensions: [0.362, 0.45, 0.02]
        - type: box
          dimensions: [0.362, 0.45, 0.02]
        - type: box
          dimensions: [0.02, 0.45, 0.318]
        - type: box
          dimensions: [0.342, 0.02, 0.318]
        - type: box
          dimensions: [0.342, 0.02, 0.318]
        - type: box
          dimensions: [0.02, 0.033, 0.318]
        - type: box
          dimensions: [0.02, 0.057, 0.318]
        - type: box
          dimensions: [0.02, 0.32, 0.041]
        - type: box
          dimensions: [0.02, 0.32, 0.055]
      primitive_poses:
        - position: {x: 0.57, y: 0.151, z: 0.157}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.57, y: 0.151, z: 0.495}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.741, y: 0.151, z: 0.326}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.56, y: -0.064, z: 0.326}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.56, y: 0.366, z: 0.326}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.399, y: -0.038, z: 0.326}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.399, y: 0.327, z: 0.326}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.399, y: 0.138, z: 0.187}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.399, y: 0.138, z: 0.458}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
