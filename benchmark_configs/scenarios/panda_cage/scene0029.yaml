name: panda_cage_0029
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
          dimensions: [0.1, 0.1, 0.267]
      primitive_poses:
        - position: {x: 0.598, y: -0.079, z: 0.133}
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
          dimensions: [0.396, 0.368, 0.02]
        - type: box
          dimensions: [0.396, 0.368, 0.02]
        - type: box
          dimensions: [0.02, 0.368, 0.322]
        - type: box
          dimensions: [0.376, 0.02, 0.322]
        - type: box
          dimensions: [0.376, 0.02, 0.322]
        - type: box
          dimensions: [0.02, 0.021, 0.322]
        - type: box
          dimensions: [0.02, 0.052, 0.322]
        - type: box
          dimensions: [0.02, 0.255, 0.054]
        - type: box
          dimensions: [0.02, 0.255, 0.029]
      primitive_poses:
        - position: {x: 0.598, y: -0.079, z: 0.277}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.598, y: -0.079, z: 0.618}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.786, y: -0.079, z: 0.448}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.588, y: -0.253, z: 0.448}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.588, y: 0.095, z: 0.448}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.41, y: -0.232, z: 0.448}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.41, y: 0.059, z: 0.448}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.41, y: -0.094, z: 0.314}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.41, y: -0.094, z: 0.594}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
