name: panda_cage_0049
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
          dimensions: [0.1, 0.1, 0.137]
      primitive_poses:
        - position: {x: 0.502, y: -0.173, z: 0.069}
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
          dimensions: [0.372, 0.458, 0.02]
        - type: box
          dimensions: [0.372, 0.458, 0.02]
        - type: box
          dimensions: [0.02, 0.458, 0.287]
        - type: box
          dimensions: [0.352, 0.02, 0.287]
        - type: box
          dimensions: [0.352, 0.02, 0.287]
        - type: box
          dimensions: [0.02, 0.054, 0.287]
        - type: box
          dimensions: [0.02, 0.089, 0.287]
        - type: box
          dimensions: [0.02, 0.275, 0.035]
        - type: box
          dimensions: [0.02, 0.275, 0.037]
      primitive_poses:
        - position: {x: 0.502, y: -0.173, z: 0.147}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.502, y: -0.173, z: 0.455}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.678, y: -0.173, z: 0.301}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.492, y: -0.392, z: 0.301}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.492, y: 0.046, z: 0.301}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.326, y: -0.355, z: 0.301}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.326, y: -0.008, z: 0.301}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.326, y: -0.19, z: 0.175}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.326, y: -0.19, z: 0.426}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
