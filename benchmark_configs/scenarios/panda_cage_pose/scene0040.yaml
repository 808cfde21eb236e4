name: panda_cage_0040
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
          dimensions: [0.1, 0.1, 0.185]
      primitive_poses:
        - position: {x: 0.52, y: 0.151, z: 0.093}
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
          dimensions: [0.41, 0.468, 0.02]
        - type: box
          dimensions: [0.41, 0.468, 0.02]
        - type: box
          dimensions: [0.02, 0.468, 0.361]
        - type: box
          dimensions: [0.39, 0.02, 0.361]
        - type: box
          dimensions: [0.39, 0.02, 0.361]
        - type: box
          dimensions: [0.02, 0.028, 0.361]
        - type: box
          dimensions: [0.02, 0.101, 0.361]
        - type: box
          dimensions: [0.02, 0.3, 0.045]
        - type: box
          dimensions: [0.02, 0.3, 0.07]
      primitive_poses:
        - position: {x: 0.52, y: 0.151, z: 0.195}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.52, y: 0.151, z: 0.576}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.715, y: 0.151, z: 0.386}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.51, y: -0.074, z: 0.386}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.51, y: 0.375, z: 0.386}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.324, y: -0.05, z: 0.386}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.324, y: 0.314, z: 0.386}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.324, y: 0.114, z: 0.228}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.324, y: 0.114, z: 0.531}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
