name: panda_cage_0055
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
          dimensions: [0.1, 0.1, 0.212]
      primitive_poses:
        - position: {x: 0.546, y: 0.219, z: 0.106}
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
          dimensions: [0.368, 0.402, 0.02]
        - type: box
          dimensions: [0.368, 0.402, 0.02]
        - type: box
          dimensions: [0.02, 0.402, 0.303]
        - type: box
          dimensions: [0.348, 0.02, 0.303]
        - type: box
          dimensions: [0.348, 0.02, 0.303]
        - type: box
          dimensions: [0.02, 0.02, 0.303]
        - type: box
          dimensions: [0.02, 0.037, 0.303]
        - type: box
          dimensions: [0.02, 0.305, 0.024]
        - type: box
          dimensions: [0.02, 0.305, 0.026]
      primitive_poses:
        - position: {x: 0.546, y: 0.219, z: 0.222}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.546, y: 0.219, z: 0.546}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.72, y: 0.219, z: 0.384}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.536, y: 0.028, z: 0.384}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.536, y: 0.41, z: 0.384}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.372, y: 0.048, z: 0.384}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.372, y: 0.382, z: 0.384}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.372, y: 0.211, z: 0.244}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.372, y: 0.211, z: 0.523}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
