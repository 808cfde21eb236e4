name: panda_cage_0074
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
          dimensions: [0.1, 0.1, 0.18]
      primitive_poses:
        - position: {x: 0.533, y: 0.246, z: 0.09}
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
          dimensions: [0.359, 0.443, 0.02]
        - type: box
          dimensions: [0.359, 0.443, 0.02]
        - type: box
          dimensions: [0.02, 0.443, 0.315]
        - type: box
          dimensions: [0.339, 0.02, 0.315]
        - type: box
          dimensions: [0.339, 0.02, 0.315]
        - type: box
          dimensions: [0.02, 0.037, 0.315]
        - type: box
          dimensions: [0.02, 0.061, 0.315]
        - type: box
          dimensions: [0.02, 0.305, 0.048]
        - type: box
          dimensions: [0.02, 0.305, 0.041]
      primitive_poses:
        - position: {x: 0.533, y: 0.246, z: 0.19}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.533, y: 0.246, z: 0.525}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.702, y: 0.246, z: 0.358}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.523, y: 0.035, z: 0.358}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.523, y: 0.458, z: 0.358}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.363, y: 0.063, z: 0.358}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.363, y: 0.417, z: 0.358}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.363, y: 0.234, z: 0.224}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.363, y: 0.234, z: 0.495}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
