name: panda_cage_0051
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
          dimensions: [0.1, 0.1, 0.265]
      primitive_poses:
        - position: {x: 0.541, y: -0.207, z: 0.133}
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
          dimensions: [0.383, 0.436, 0.02]
        - type: box
          dimensions: [0.383, 0.436, 0.02]
        - type: box
          dimensions: [0.02, 0.436, 0.365]
        - type: box
          dimensions: [0.363, 0.02, 0.365]
        - type: box
          dimensions: [0.363, 0.02, 0.365]
        - type: box
          dimensions: [0.02, 0.075, 0.365]
        - type: box
          dimensions: [0.02, 0.022, 0.365]
        - type: box
          dimensions: [0.02, 0.299, 0.024]
        - type: box
          dimensions: [0.02, 0.299, 0.094]
      primitive_poses:
        - position: {x: 0.541, y: -0.207, z: 0.275}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.541, y: -0.207, z: 0.661}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.723, y: -0.207, z: 0.468}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.531, y: -0.415, z: 0.468}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.531, y: 0.001, z: 0.468}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.36, y: -0.368, z: 0.468}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.36, y: -0.02, z: 0.468}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.36, y: -0.181, z: 0.297}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.36, y: -0.181, z: 0.604}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
