name: panda_shelf_0030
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
          dimensions: [0.369, 0.78, 0.02]
        - type: box
          dimensions: [0.369, 0.78, 0.02]
        - type: box
          dimensions: [0.369, 0.78, 0.02]
        - type: box
          dimensions: [0.369, 0.02, 0.907]
        - type: box
          dimensions: [0.369, 0.02, 0.907]
        - type: box
          dimensions: [0.02, 0.82, 0.907]
        - type: box
          dimensions: [0.369, 0.02, 0.653]
      primitive_poses:
        - position: {x: 0.695, y: 0.109, z: 0.224}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.695, y: 0.109, z: 0.56}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.695, y: 0.109, z: 0.897}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.695, y: -0.291, z: 0.453}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.695, y: 0.509, z: 0.453}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.89, y: 0.109, z: 0.453}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.695, y: 0.202, z: 0.56}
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
          dimensions: [0.119, 0.025]
      primitive_poses:
        - position: {x: 0.802, y: 0.398, z: 0.294}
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
          dimensions: [0.168, 0.035]
      primitive_poses:
        - position: {x: 0.581, y: 0.32, z: 0.318}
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
          dimensions: [0.174, 0.039]
      primitive_poses:
        - position: {x: 0.711, y: -0.068, z: 0.657}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: object_1_1
      header: {frame_id: panda_link0}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: cylinder
          dimensions: [0.104, 0.027]
      primitive_poses:
        - position: {x: 0.605, y: 0.397, z: 0.622}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
