name: panda_shelf_0036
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
          dimensions: [0.36, 0.925, 0.02]
        - type: box
          dimensions: [0.36, 0.925, 0.02]
        - type: box
          dimensions: [0.36, 0.925, 0.02]
        - type: box
          dimensions: [0.36, 0.925, 0.02]
        - type: box
          dimensions: [0.36, 0.02, 0.953]
        - type: box
          dimensions: [0.36, 0.02, 0.953]
        - type: box
          dimensions: [0.02, 0.965, 0.953]
      primitive_poses:
        - position: {x: 0.712, y: 0.119, z: 0.076}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.712, y: 0.119, z: 0.365}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.712, y: 0.119, z: 0.654}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.712, y: 0.119, z: 0.943}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.712, y: -0.353, z: 0.477}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.712, y: 0.592, z: 0.477}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.902, y: 0.119, z: 0.477}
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
          dimensions: [0.103, 0.036]
      primitive_poses:
        - position: {x: 0.769, y: 0.347, z: 0.137}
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
          dimensions: [0.114, 0.036]
      primitive_poses:
        - position: {x: 0.766, y: 0.376, z: 0.143}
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
          dimensions: [0.114, 0.037]
      primitive_poses:
        - position: {x: 0.66, y: 0.446, z: 0.721}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: object_2_1
      header: {frame_id: panda_link0}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: cylinder
          dimensions: [0.108, 0.035]
      primitive_poses:
        - position: {x: 0.675, y: 0.307, z: 0.718}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
