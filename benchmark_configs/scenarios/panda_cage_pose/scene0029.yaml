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
          dimensions: [0.1, 0.1, 0.257]
      primitive_poses:
        - position: {x: 0.514, y: 0.109, z: 0.128}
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
          dimensions: [0.418, 0.441, 0.02]
        - type: box
          dimensions: [0.418, 0.441, 0.02]
        - type: box
          dimensions: [0.02, 0.441, 0.342]
        - type: box
          dimensions: [0.398, 0.02, 0.342]
        - type: box
          dimensions: [0.398, 0.02, 0.342]
        - type: box
          dimensions: [0.02, 0.042, 0.342]
        - type: box
          dimensions: [0.02, 0.029, 0.342]
        - type: box
          dimensions: [0.02, 0.329, 0.033]
        - type: box
          dimensions: [0.02, 0.329, 0.038]
      primitive_poses:
        - position: {x: 0.514, y: 0.109, z: 0.267}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.514, y: 0.109, z: 0.629}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.713, y: 0.109, z: 0.448}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.504, y: -0.101, z: 0.448}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.504, y: 0.32, z: 0.448}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.315, y: -0.07, z: 0.448}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.315, y: 0.295, z: 0.448}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.315, y: 0.115, z: 0.293}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.315, y: 0.115, z: 0.6}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
