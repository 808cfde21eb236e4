name: panda_cage_0019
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
          dimensions: [0.1, 0.1, 0.205]
      primitive_poses:
        - position: {x: 0.502, y: -0.221, z: 0.102}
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
          dimensions: [0.346, 0.416, 0.02]
        - type: box
          dimensions: [0.346, 0.416, 0.02]
        - type: box
          dimensions: [0.02, 0.416, 0.35]
        - type: box
          dimensions: [0.326, 0.02, 0.35]
        - type: box
          dimensions: [0.326, 0.02, 0.35]
        - type: box
          dimensions: [0.02, 0.022, 0.35]
        - type: box
          dimensions: [0.02, 0.03, 0.35]
        - type: box
          dimensions: [0.02, 0.324, 0.023]
        - type: box
          dimensions: [0.02, 0.324, 0.095]
      primitive_poses:
        - position: {x: 0.502, y: -0.221, z: 0.215}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.502, y: -0.221, z: 0.584}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.665, y: -0.221, z: 0.399}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.492, y: -0.419, z: 0.399}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.492, y: -0.023, z: 0.399}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.34, y: -0.398, z: 0.399}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.34, y: -0.048, z: 0.399}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.34, y: -0.224, z: 0.236}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.34, y: -0.224, z: 0.527}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
