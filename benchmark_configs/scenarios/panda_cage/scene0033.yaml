name: panda_cage_0033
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
          dimensions: [0.1, 0.1, 0.196]
      primitive_poses:
        - position: {x: 0.508, y: -0.224, z: 0.098}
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
          dimensions: [0.374, 0.415, 0.02]
        - type: box
          dimensions: [0.374, 0.415, 0.02]
        - type: box
          dimensions: [0.02, 0.415, 0.368]
        - type: box
          dimensions: [0.354, 0.02, 0.368]
        - type: box
          dimensions: [0.354, 0.02, 0.368]
        - type: box
          dimensions: [0.02, 0.031, 0.368]
        - type: box
          dimensions: [0.02, 0.045, 0.368]
        - type: box
          dimensions: [0.02, 0.3, 0.032]
        - type: box
          dimensions: [0.02, 0.3, 0.064]
      primitive_poses:
        - position: {x: 0.508, y: -0.224, z: 0.206}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.508, y: -0.224, z: 0.594}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.685, y: -0.224, z: 0.4}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.498, y: -0.422, z: 0.4}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.498, y: -0.027, z: 0.4}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.331, y: -0.397, z: 0.4}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.331, y: -0.059, z: 0.4}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.331, y: -0.231, z: 0.231}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.331, y: -0.231, z: 0.551}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
