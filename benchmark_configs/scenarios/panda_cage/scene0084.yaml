name: panda_cage_0084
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
          dimensions: [0.1, 0.1, 0.193]
      primitive_poses:
        - position: {x: 0.51, y: -0.242, z: 0.096}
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
          dimensions: [0.346, 0.455, 0.02]
        - type: box
          dimensions: [0.346, 0.455, 0.02]
        - type: box
          dimensions: [0.02, 0.455, 0.355]
        - type: box
          dimensions: [0.326, 0.02, 0.355]
        - type: box
          dimensions: [0.326, 0.02, 0.355]
        - type: box
          dimensions: [0.02, 0.088, 0.355]
        - type: box
          dimensions: [0.02, 0.04, 0.355]
        - type: box
          dimensions: [0.02, 0.288, 0.034]
        - type: box
          dimensions: [0.02, 0.288, 0.043]
      primitive_poses:
        - position: {x: 0.51, y: -0.242, z: 0.203}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.51, y: -0.242, z: 0.578}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.673, y: -0.242, z: 0.39}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.5, y: -0.459, z: 0.39}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.5, y: -0.024, z: 0.39}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.347, y: -0.405, z: 0.39}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.347, y: -0.054, z: 0.39}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.347, y: -0.218, z: 0.23}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.347, y: -0.218, z: 0.546}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
