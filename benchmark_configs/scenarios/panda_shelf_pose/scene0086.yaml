name: panda_shelf_0086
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
          dimensions: [0.307, 0.802, 0.02]
        - type: box
          dimensions: [0.307, 0.802, 0.02]
        - type: box
          dimensions: [0.307, 0.802, 0.02]
        - type: box
          dimensions: [0.307, 0.802, 0.02]
        - type: box
          dimensions: [0.307, 0.02, 1.1]
        - type: box
          dimensions: [0.307, 0.02, 1.1]
        - type: box
          dimensions: [0.02, 0.842, 1.1]
      primitive_poses:
        - position: {x: 0.681, y: 0.031, z: 0.187}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.681, y: 0.031, z: 0.488}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.681, y: 0.031, z: 0.789}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.681, y: 0.031, z: 1.09}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.681, y: -0.38, z: 0.55}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.681, y: 0.442, z: 0.55}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.845, y: 0.031, z: 0.55}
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
          dimensions: [0.155, 0.027]
      primitive_poses:
        - position: {x: 0.737, y: -0.07, z: 0.576}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
