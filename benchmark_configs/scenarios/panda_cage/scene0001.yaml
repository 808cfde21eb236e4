name: panda_cage_0001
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
          dimensions: [0.1, 0.1, 0.151]
      primitive_poses:
        - position: {x: 0.579, y: 0.218, z: 0.075}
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
          dimensions: [0.411, 0.468, 0.02]
        - type: box
          dimensions: [0.411, 0.468, 0.02]
        - type: box
          dimensions: [0.02, 0.468, 0.305]
        - type: box
          dimensions: [0.391, 0.02, 0.305]
        - type: box
          dimensions: [0.391, 0.02, 0.305]
        - type: box
          dimensions: [0.02, 0.076, 0.305]
        - type: box
          dimensions: [0.02, 0.042, 0.305]
        - type: box
          dimensions: [0.02, 0.309, 0.051]
        - type: box
          dimensions: [0.02, 0.309, 0.021]
      primitive_poses:
        - position: {x: 0.579, y: 0.218, z: 0.161}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.579, y: 0.218, z: 0.486}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.774, y: 0.218, z: 0.323}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.569, y: -0.006, z: 0.323}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.569, y: 0.441, z: 0.323}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.383, y: 0.042, z: 0.323}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.383, y: 0.41, z: 0.323}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.383, y: 0.234, z: 0.196}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.383, y: 0.234, z: 0.466}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
