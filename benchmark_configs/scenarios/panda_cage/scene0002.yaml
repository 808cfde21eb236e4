name: panda_cage_0002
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
          dimensions: [0.1, 0.1, 0.198]
      primitive_poses:
        - position: {x: 0.585, y: -0.204, z: 0.099}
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
          dimensions: [0.405, 0.444, 0.02]
        - type: box
          dimensions: [0.405, 0.444, 0.02]
        - type: box
          dimensions: [0.02, 0.444, 0.323]
        - type: box
          dimensions: [0.385, 0.02, 0.323]
        - type: box
          dimensions: [0.385, 0.02, 0.323]
        - type: box
          dimensions: [0.02, 0.051, 0.323]
        - type: box
          dimensions: [0.02, 0.118, 0.323]
        - type: box
          dimensions: [0.02, 0.236, 0.071]
        - type: box
          dimensions: [0.02, 0.236, 0.035]
      primitive_poses:
        - position: {x: 0.585, y: -0.204, z: 0.208}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.585, y: -0.204, z: 0.551}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.778, y: -0.204, z: 0.38}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.575, y: -0.416, z: 0.38}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.575, y: 0.008, z: 0.38}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.393, y: -0.381, z: 0.38}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.393, y: -0.061, z: 0.38}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.393, y: -0.237, z: 0.254}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.393, y: -0.237, z: 0.523}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
