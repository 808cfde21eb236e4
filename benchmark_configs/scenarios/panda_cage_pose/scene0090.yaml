name: panda_cage_0090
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
          dimensions: [0.1, 0.1, 0.263]
      primitive_poses:
        - position: {x: 0.559, y: -0.204, z: 0.131}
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
          dimensions: [0.415, 0.489, 0.02]
        - type: box
          dimensions: [0.415, 0.489, 0.02]
        - type: box
          dimensions: [0.02, 0.489, 0.315]
        - type: box
          dimensions: [0.395, 0.02, 0.315]
        - type: box
          dimensions: [0.395, 0.02, 0.315]
        - type: box
          dimensions: [0.02, 0.039, 0.315]
        - type: box
          dimensions: [0.02, 0.086, 0.315]
        - type: box
          dimensions: [0.02, 0.324, 0.047]
        - type: box
          dimensions: [0.02, 0.324, 0.033]
      primitive_poses:
        - position: {x: 0.559, y: -0.204, z: 0.273}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.559, y: -0.204, z: 0.608}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.757, y: -0.204, z: 0.44}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.549, y: -0.438, z: 0.44}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.549, y: 0.031, z: 0.44}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.362, y: -0.409, z: 0.44}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.362, y: -0.023, z: 0.44}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.362, y: -0.228, z: 0.306}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.362, y: -0.228, z: 0.581}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
