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
          dimensions: [0.369, 0.376, 0.02]
        - type: box
          dimensions: [0.369, 0.376, 0.02]
        - type: box
          dimensions: [0.02, 0.376, 0.338]
        - type: box
          dimensions: [0.349, 0.02, 0.338]
        - type: box
          dimensions: [0.349, 0.02, 0.338]
        - type: box
          dimensions: [0.02, 0.023, 0.338]
        - type: box
          dimensions: [0.02, 0.048, 0.338]
        - type: box
          dimensions: [0.02, 0.265, 0.036]
        - type: box
          dimensions: [0.02, 0.265, 0.106]
      primitive_poses:
        - position: {x: 0.543, y: 0.161, z: 0.225}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.543, y: 0.161, z: 0.583}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.718, y: 0.161, z: 0.404}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.533, y: -0.017, z: 0.404}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.533, y: 0.339, z: 0.404}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.369, y: 0.005, z: 0.404}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.369, y: 0.305, z: 0.404}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.369, y: 0.149, z: 0.253}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.369, y: 0.149, z: 0.52}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
