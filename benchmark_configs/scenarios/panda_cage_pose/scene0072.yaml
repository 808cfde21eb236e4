name: panda_cage_0072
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
          dimensions: [0.1, 0.1, 0.215]
      primitive_poses:
        - position: {x: 0.543, y: 0.161, z: 0.108}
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
          dimensions: [0.369, 0.43, 0.02]
        - type: box
          dimensions: [0.369, 0.43, 0.02]
        - type: box
          dimensions: [0.02, 0.43, 0.378]
        - type: box
          dimensions: [0.349, 0.02, 0.378]
        - type: box
          dimensions: [0.349, 0.02, 0.378]
        - type: box
          dimensions: [0.02, 0.022, 0.378]
        - type: box
          dimensions: [0.02, 0.042, 0.378]
        - type: box
          dimensions: [0.02, 0.325, 0.038]
        - type: box
          dimensions: [0.02, 0.325, 0.113]
      primitive_poses:
        - position: {x: 0.543, y: 0.161, z: 0.225}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.543, y: 0.161, z: 0.623}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.718, y: 0.161, z: 0.424}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.533, y: -0.044, z: 0.424}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.533, y: 0.366, z: 0.424}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.369, y: -0.023, z: 0.424}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.369, y: 0.335, z: 0.424}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.369, y: 0.151, z: 0.254}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.369, y: 0.151, z: 0.556}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
