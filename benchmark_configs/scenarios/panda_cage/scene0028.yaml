name: panda_cage_0028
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
          dimensions: [0.1, 0.1, 0.282]
      primitive_poses:
        - position: {x: 0.545, y: 0.202, z: 0.141}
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
          dimensions: [0.362, 0.492, 0.02]
        - type: box
          dimensions: [0.362, 0.492, 0.02]
        - type: box
          dimensions: [0.02, 0.492, 0.306]
        - type: box
          dimensions: [0.342, 0.02, 0.306]
        - type: box
          dimensions: [0.342, 0.02, 0.306]
        - type: box
          dimensions: [0.02, 0.104, 0.306]
        - type: box
          dimensions: [0.02, 0.028, 0.306]
        - type: box
          dimensions: [0.02, 0.32, 0.027]
        - type: box
          dimensions: [0.02, 0.32, 0.027]
      primitive_poses:
        - position: {x: 0.545, y: 0.202, z: 0.292}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.545, y: 0.202, z: 0.618}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.716, y: 0.202, z: 0.455}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.535, y: -0.034, z: 0.455}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.535, y: 0.438, z: 0.455}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.374, y: 0.028, z: 0.455}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.374, y: 0.414, z: 0.455}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.374, y: 0.24, z: 0.315}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.374, y: 0.24, z: 0.595}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
