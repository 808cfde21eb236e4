name: panda_cage_0023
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
          dimensions: [0.1, 0.1, 0.139]
      primitive_poses:
        - position: {x: 0.542, y: 0.201, z: 0.069}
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
          dimensions: [0.417, 0.487, 0.02]
        - type: box
          dimensions: [0.417, 0.487, 0.02]
        - type: box
          dimensions: [0.02, 0.487, 0.328]
        - type: box
          dimensions: [0.397, 0.02, 0.328]
        - type: box
          dimensions: [0.397, 0.02, 0.328]
        - type: box
          dimensions: [0.02, 0.067, 0.328]
        - type: box
          dimensions: [0.02, 0.092, 0.328]
        - type: box
          dimensions: [0.02, 0.288, 0.023]
        - type: box
          dimensions: [0.02, 0.288, 0.065]
      primitive_poses:
        - position: {x: 0.542, y: 0.201, z: 0.149}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.542, y: 0.201, z: 0.497}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.74, y: 0.201, z: 0.323}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.532, y: -0.032, z: 0.323}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.532, y: 0.435, z: 0.323}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.343, y: 0.011, z: 0.323}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.343, y: 0.379, z: 0.323}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.343, y: 0.189, z: 0.17}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.343, y: 0.189, z: 0.454}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
