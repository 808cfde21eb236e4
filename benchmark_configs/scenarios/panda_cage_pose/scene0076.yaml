name: panda_cage_0076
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
          dimensions: [0.1, 0.1, 0.156]
      primitive_poses:
        - position: {x: 0.579, y: -0.06, z: 0.078}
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
          dimensions: [0.347, 0.433, 0.02]
        - type: box
          dimensions: [0.347, 0.433, 0.02]
        - type: box
          dimensions: [0.02, 0.433, 0.362]
        - type: box
          dimensions: [0.327, 0.02, 0.362]
        - type: box
          dimensions: [0.327, 0.02, 0.362]
        - type: box
          dimensions: [0.02, 0.052, 0.362]
        - type: box
          dimensions: [0.02, 0.051, 0.362]
        - type: box
          dimensions: [0.02, 0.29, 0.055]
        - type: box
          dimensions: [0.02, 0.29, 0.078]
      primitive_poses:
        - position: {x: 0.579, y: -0.06, z: 0.166}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.579, y: -0.06, z: 0.548}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.743, y: -0.06, z: 0.357}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.569, y: -0.267, z: 0.357}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.569, y: 0.146, z: 0.357}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.416, y: -0.231, z: 0.357}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.416, y: 0.11, z: 0.357}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.416, y: -0.06, z: 0.204}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.416, y: -0.06, z: 0.499}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
