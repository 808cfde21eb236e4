name: panda_cage_0078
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
          dimensions: [0.1, 0.1, 0.214]
      primitive_poses:
        - position: {x: 0.566, y: -0.228, z: 0.107}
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
          dimensions: [0.349, 0.495, 0.02]
        - type: box
          dimensions: [0.349, 0.495, 0.02]
        - type: box
          dimensions: [0.02, 0.495, 0.312]
        - type: box
          dimensions: [0.329, 0.02, 0.312]
        - type: box
          dimensions: [0.329, 0.02, 0.312]
        - type: box
          dimensions: [0.02, 0.039, 0.312]
        - type: box
          dimensions: [0.02, 0.121, 0.312]
        - type: box
          dimensions: [0.02, 0.295, 0.05]
        - type: box
          dimensions: [0.02, 0.295, 0.027]
      primitive_poses:
        - position: {x: 0.566, y: -0.228, z: 0.224}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.566, y: -0.228, z: 0.556}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.731, y: -0.228, z: 0.39}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.556, y: -0.465, z: 0.39}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.556, y: 0.01, z: 0.39}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.402, y: -0.436, z: 0.39}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.402, y: -0.06, z: 0.39}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.402, y: -0.269, z: 0.259}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.402, y: -0.269, z: 0.532}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
