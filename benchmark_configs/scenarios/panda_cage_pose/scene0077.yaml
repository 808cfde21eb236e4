name: panda_cage_0077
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
          dimensions: [0.1, 0.1, 0.132]
      primitive_poses:
        - position: {x: 0.616, y: 0.17, z: 0.066}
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
          dimensions: [0.355, 0.429, 0.02]
        - type: box
          dimensions: [0.355, 0.429, 0.02]
        - type: box
          dimensions: [0.02, 0.429, 0.356]
        - type: box
          dimensions: [0.335, 0.02, 0.356]
        - type: box
          dimensions: [0.335, 0.02, 0.356]
        - type: box
          dimensions: [0.02, 0.07, 0.356]
        - type: box
          dimensions: [0.02, 0.033, 0.356]
        - type: box
          dimensions: [0.02, 0.286, 0.06]
        - type: box
          dimensions: [0.02, 0.286, 0.024]
      primitive_poses:
        - position: {x: 0.616, y: 0.17, z: 0.142}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.616, y: 0.17, z: 0.518}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.784, y: 0.17, z: 0.33}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.606, y: -0.035, z: 0.33}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.606, y: 0.374, z: 0.33}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.449, y: 0.01, z: 0.33}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.449, y: 0.348, z: 0.33}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.449, y: 0.188, z: 0.182}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.449, y: 0.188, z: 0.496}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
