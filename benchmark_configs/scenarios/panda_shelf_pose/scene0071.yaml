name: panda_shelf_0071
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
          dimensions: [1.6, 1.6, 0.04]
      primitive_poses:
        - position: {x: 0.4, y: 0.0, z: -0.021}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: shelf
      header: {frame_id: panda_link0}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.346, 0.822, 0.02]
        - type: box
          dimensions: [0.346, 0.822, 0.02]
        - type: box
          dimensions: [0.346, 0.822, 0.02]
        - type: box
          dimensions: [0.346, 0.822, 0.02]
        - type: box
          dimensions: [0.346, 0.02, 1.1]
        - type: box
          dimensions: [0.346, 0.02, 1.1]
        - type: box
          dimensions: [0.02, 0.862, 1.1]
      primitive_poses:
        - position: {x: 0.739, y: -0.114, z: 0.19}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.739, y: -0.114, z: 0.49}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.739, y: -0.114, z: 0.79}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.739, y: -0.114, z: 1.09}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.739, y: -0.535, z: 0.55}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.739, y: 0.307, z: 0.55}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.922, y: -0.114, z: 0.55}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: object_1_0
      header: {frame_id: panda_link0}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: cylinder
          dimensions: [0.152, 0.033]
      primitive_poses:
        - position: {x: 0.807, y: 0.085, z: 0.576}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: object_2_0
      header: {frame_id: panda_link0}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: cylinder
          dimensions: [0.174, 0.036]
      primitive_poses:
        - position: {x: 0.824, y: 0.043, z: 0.887}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
