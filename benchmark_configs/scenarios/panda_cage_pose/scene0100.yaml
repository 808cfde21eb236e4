name: panda_cage_0100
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
          dimensions: [0.1, 0.1, 0.263]
      primitive_poses:
        - position: {x: 0.611, y: -0.182, z: 0.132}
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
          dimensions: [0.414, 0.441, 0.02]
        - type: box
          dimensions: [0.414, 0.441, 0.02]
        - type: box
          dimensions: [0.02, 0.441, 0.314]
        - type: box
          dimensions: [0.394, 0.02, 0.314]
        - type: box
          dimensions: [0.394, 0.02, 0.314]
        - type: box
          dimensions: [0.02, 0.1, 0.314]
        - type: box
          dimensions: [0.02, 0.043, 0.314]
        - type: box
          dimensions: [0.02, 0.257, 0.032]
        - type: box
          dimensions: [0.02, 0.257, 0.044]
      primitive_poses:
        - position: {x: 0.611, y: -0.182, z: 0.273}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.611, y: -0.182, z: 0.607}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.808, y: -0.182, z: 0.44}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.601, y: -0.393, z: 0.44}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.601, y: 0.028, z: 0.44}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.414, y: -0.332, z: 0.44}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.414, y: -0.004, z: 0.44}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.414, y: -0.154, z: 0.299}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.414, y: -0.154, z: 0.575}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
