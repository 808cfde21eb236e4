name: panda_cage_0005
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
          dimensions: [0.1, 0.1, 0.267]
      primitive_poses:
        - position: {x: 0.523, y: -0.125, z: 0.134}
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
          dimensions: [0.349, 0.467, 0.02]
        - type: box
          dimensions: [0.349, 0.467, 0.02]
        - type: box
          dimensions: [0.02, 0.467, 0.339]
        - type: box
          dimensions: [0.329, 0.02, 0.339]
        - type: box
          dimensions: [0.329, 0.02, 0.339]
        - type: box
          dimensions: [0.02, 0.043, 0.339]
        - type: box
          dimensions: [0.02, 0.069, 0.339]
        - type: box
          dimensions: [0.02, 0.314, 0.026]
        - type: box
          dimensions: [0.02, 0.314, 0.058]
      primitive_poses:
        - position: {x: 0.523, y: -0.125, z: 0.277}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.523, y: -0.125, z: 0.636}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.687, y: -0.125, z: 0.457}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.513, y: -0.348, z: 0.457}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.513, y: 0.098, z: 0.457}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.358, y: -0.317, z: 0.457}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.358, y: 0.054, z: 0.457}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.358, y: -0.138, z: 0.301}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.358, y: -0.138, z: 0.597}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
