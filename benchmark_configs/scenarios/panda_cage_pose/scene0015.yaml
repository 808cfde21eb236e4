name: panda_cage_0015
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
          dimensions: [0.1, 0.1, 0.278]
      primitive_poses:
        - position: {x: 0.54, y: 0.203, z: 0.139}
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
          dimensions: [0.362, 0.429, 0.02]
        - type: box
          dimensions: [0.362, 0.429, 0.02]
        - type: box
          dimensions: [0.02, 0.429, 0.358]
        - type: box
          dimensions: [0.342, 0.02, 0.358]
        - type: box
          dimensions: [0.342, 0.02, 0.358]
        - type: box
          dimensions: [0.02, 0.024, 0.358]
        - type: box
          dimensions: [0.02, 0.052, 0.358]
        - type: box
          dimensions: [0.02, 0.313, 0.055]
        - type: box
          dimensions: [0.02, 0.313, 0.029]
      primitive_poses:
        - position: {x: 0.54, y: 0.203, z: 0.288}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.54, y: 0.203, z: 0.666}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.711, y: 0.203, z: 0.477}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.53, y: -0.002, z: 0.477}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.53, y: 0.407, z: 0.477}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.37, y: 0.02, z: 0.477}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.37, y: 0.371, z: 0.477}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.37, y: 0.189, z: 0.326}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.37, y: 0.189, z: 0.642}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
