name: panda_cage_0061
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
          dimensions: [0.1, 0.1, 0.248]
      primitive_poses:
        - position: {x: 0.53, y: 0.204, z: 0.124}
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
          dimensions: [0.393, 0.493, 0.02]
        - type: box
          dimensions: [0.393, 0.493, 0.02]
        - type: box
          dimensions: [0.02, 0.493, 0.34]
        - type: box
          dimensions: [0.373, 0.02, 0.34]
        - type: box
          dimensions: [0.373, 0.02, 0.34]
        - type: box
          dimensions: [0.02, 0.098, 0.34]
        - type: box
          dimensions: [0.02, 0.029, 0.34]
        - type: box
          dimensions: [0.02, 0.326, 0.027]
        - type: box
          dimensions: [0.02, 0.326, 0.067]
      primitive_poses:
        - position: {x: 0.53, y: 0.204, z: 0.258}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.53, y: 0.204, z: 0.618}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.717, y: 0.204, z: 0.438}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.52, y: -0.032, z: 0.438}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.52, y: 0.441, z: 0.438}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.344, y: 0.027, z: 0.438}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.344, y: 0.416, z: 0.438}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.344, y: 0.239, z: 0.282}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.344, y: 0.239, z: 0.575}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
