name: panda_cage_0025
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
          dimensions: [0.1, 0.1, 0.251]
      primitive_poses:
        - position: {x: 0.614, y: -0.2, z: 0.126}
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
          dimensions: [0.415, 0.405, 0.02]
        - type: box
          dimensions: [0.415, 0.405, 0.02]
        - type: box
          dimensions: [0.02, 0.405, 0.289]
        - type: box
          dimensions: [0.395, 0.02, 0.289]
        - type: box
          dimensions: [0.395, 0.02, 0.289]
        - type: box
          dimensions: [0.02, 0.039, 0.289]
        - type: box
          dimensions: [0.02, 0.095, 0.289]
        - type: box
          dimensions: [0.02, 0.232, 0.047]
        - type: box
          dimensions: [0.02, 0.232, 0.029]
      primitive_poses:
        - position: {x: 0.614, y: -0.2, z: 0.261}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.614, y: -0.2, z: 0.57}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.812, y: -0.2, z: 0.416}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.604, y: -0.393, z: 0.416}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.604, y: -0.008, z: 0.416}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.417, y: -0.364, z: 0.416}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.417, y: -0.065, z: 0.416}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.417, y: -0.228, z: 0.295}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.417, y: -0.228, z: 0.546}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
