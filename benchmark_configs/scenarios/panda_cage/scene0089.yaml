name: panda_cage_0089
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
          dimensions: [0.1, 0.1, 0.299]
      primitive_poses:
        - position: {x: 0.507, y: 0.176, z: 0.15}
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
          dimensions: [0.416, 0.43, 0.02]
        - type: box
          dimensions: [0.416, 0.43, 0.02]
        - type: box
          dimensions: [0.02, 0.43, 0.277]
        - type: box
          dimensions: [0.396, 0.02, 0.277]
        - type: box
          dimensions: [0.396, 0.02, 0.277]
        - type: box
          dimensions: [0.02, 0.066, 0.277]
        - type: box
          dimensions: [0.02, 0.052, 0.277]
        - type: box
          dimensions: [0.02, 0.272, 0.021]
        - type: box
          dimensions: [0.02, 0.272, 0.021]
      primitive_poses:
        - position: {x: 0.507, y: 0.176, z: 0.309}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.507, y: 0.176, z: 0.606}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.705, y: 0.176, z: 0.458}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.497, y: -0.029, z: 0.458}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.497, y: 0.381, z: 0.458}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.309, y: 0.014, z: 0.458}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.309, y: 0.345, z: 0.458}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.309, y: 0.183, z: 0.33}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.309, y: 0.183, z: 0.586}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
