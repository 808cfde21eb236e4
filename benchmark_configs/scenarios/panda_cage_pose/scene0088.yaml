name: panda_cage_0088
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
          dimensions: [0.1, 0.1, 0.272]
      primitive_poses:
        - position: {x: 0.515, y: -0.23, z: 0.136}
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
          dimensions: [0.341, 0.365, 0.02]
        - type: box
          dimensions: [0.341, 0.365, 0.02]
        - type: box
          dimensions: [0.02, 0.365, 0.31]
        - type: box
          dimensions: [0.321, 0.02, 0.31]
        - type: box
          dimensions: [0.321, 0.02, 0.31]
        - type: box
          dimensions: [0.02, 0.027, 0.31]
        - type: box
          dimensions: [0.02, 0.051, 0.31]
        - type: box
          dimensions: [0.02, 0.247, 0.069]
        - type: box
          dimensions: [0.02, 0.247, 0.047]
      primitive_poses:
        - position: {x: 0.515, y: -0.23, z: 0.282}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.515, y: -0.23, z: 0.612}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.676, y: -0.23, z: 0.447}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.505, y: -0.403, z: 0.447}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.505, y: -0.058, z: 0.447}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.355, y: -0.379, z: 0.447}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.355, y: -0.093, z: 0.447}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.355, y: -0.242, z: 0.327}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.355, y: -0.242, z: 0.579}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
