name: panda_cage_0034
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
          dimensions: [0.1, 0.1, 0.209]
      primitive_poses:
        - position: {x: 0.508, y: 0.201, z: 0.105}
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
          dimensions: [0.35, 0.434, 0.02]
        - type: box
          dimensions: [0.35, 0.434, 0.02]
        - type: box
          dimensions: [0.02, 0.434, 0.337]
        - type: box
          dimensions: [0.33, 0.02, 0.337]
        - type: box
          dimensions: [0.33, 0.02, 0.337]
        - type: box
          dimensions: [0.02, 0.04, 0.337]
        - type: box
          dimensions: [0.02, 0.05, 0.337]
        - type: box
          dimensions: [0.02, 0.304, 0.029]
        - type: box
          dimensions: [0.02, 0.304, 0.045]
      primitive_poses:
        - position: {x: 0.508, y: 0.201, z: 0.219}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.508, y: 0.201, z: 0.577}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.673, y: 0.201, z: 0.398}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.498, y: -0.006, z: 0.398}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.498, y: 0.409, z: 0.398}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.343, y: 0.024, z: 0.398}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.343, y: 0.374, z: 0.398}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.343, y: 0.196, z: 0.244}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.343, y: 0.196, z: 0.544}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
