name: panda_cage_0099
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
          dimensions: [0.1, 0.1, 0.308]
      primitive_poses:
        - position: {x: 0.532, y: -0.247, z: 0.154}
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
          dimensions: [0.366, 0.404, 0.02]
        - type: box
          dimensions: [0.366, 0.404, 0.02]
        - type: box
          dimensions: [0.02, 0.404, 0.279]
        - type: box
          dimensions: [0.346, 0.02, 0.279]
        - type: box
          dimensions: [0.346, 0.02, 0.279]
        - type: box
          dimensions: [0.02, 0.061, 0.279]
        - type: box
          dimensions: [0.02, 0.056, 0.279]
        - type: box
          dimensions: [0.02, 0.246, 0.031]
        - type: box
          dimensions: [0.02, 0.246, 0.033]
      primitive_poses:
        - position: {x: 0.532, y: -0.247, z: 0.318}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.532, y: -0.247, z: 0.618}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.705, y: -0.247, z: 0.468}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.522, y: -0.439, z: 0.468}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.522, y: -0.055, z: 0.468}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.359, y: -0.398, z: 0.468}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.359, y: -0.093, z: 0.468}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.359, y: -0.244, z: 0.344}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.359, y: -0.244, z: 0.591}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
