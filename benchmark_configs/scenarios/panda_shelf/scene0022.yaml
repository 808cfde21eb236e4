name: panda_shelf_0022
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
          dimensions: [0.306, 0.722, 0.02]
        - type: box
          dimensions: [0.306, 0.722, 0.02]
        - type: box
          dimensions: [0.306, 0.722, 0.02]
        - type: box
          dimensions: [0.306, 0.02, 0.666]
        - type: box
          dimensions: [0.306, 0.02, 0.666]
        - type: box
          dimensions: [0.02, 0.762, 0.666]
      primitive_poses:
        - position: {x: 0.708, y: 0.128, z: 0.108}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.708, y: 0.128, z: 0.382}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.708, y: 0.128, z: 0.656}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.708, y: -0.243, z: 0.333}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.708, y: 0.5, z: 0.333}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.871, y: 0.128, z: 0.333}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: object_0_0
      header: {frame_id: panda_link0}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: cylinder
          dimensions: [0.086, 0.03]
      primitive_poses:
        - position: {x: 0.728, y: 0.252, z: 0.161}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: object_0_1
      header: {frame_id: panda_link0}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: cylinder
          dimensions: [0.096, 0.029]
      primitive_poses:
        - position: {x: 0.778, y: 0.318, z: 0.166}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
