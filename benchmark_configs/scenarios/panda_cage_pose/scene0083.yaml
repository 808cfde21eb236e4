name: panda_cage_0083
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
          dimensions: [0.1, 0.1, 0.302]
      primitive_poses:
        - position: {x: 0.547, y: 0.102, z: 0.151}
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
          dimensions: [0.346, 0.371, 0.02]
        - type: box
          dimensions: [0.346, 0.371, 0.02]
        - type: box
          dimensions: [0.02, 0.371, 0.302]
        - type: box
          dimensions: [0.326, 0.02, 0.302]
        - type: box
          dimensions: [0.326, 0.02, 0.302]
        - type: box
          dimensions: [0.02, 0.052, 0.302]
        - type: box
          dimensions: [0.02, 0.056, 0.302]
        - type: box
          dimensions: [0.02, 0.223, 0.032]
        - type: box
          dimensions: [0.02, 0.223, 0.033]
      primitive_poses:
        - position: {x: 0.547, y: 0.102, z: 0.312}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.547, y: 0.102, z: 0.634}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.71, y: 0.102, z: 0.473}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.537, y: -0.074, z: 0.473}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.537, y: 0.277, z: 0.473}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.384, y: -0.038, z: 0.473}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.384, y: 0.239, z: 0.473}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.384, y: 0.1, z: 0.339}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.384, y: 0.1, z: 0.608}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
