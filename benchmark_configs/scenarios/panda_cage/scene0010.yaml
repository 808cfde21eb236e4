name: panda_cage_0010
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
          dimensions: [0.1, 0.1, 0.29]
      primitive_poses:
        - position: {x: 0.599, y: 0.183, z: 0.145}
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
          dimensions: [0.356, 0.396, 0.02]
        - type: box
          dimensions: [0.356, 0.396, 0.02]
        - type: box
          dimensions: [0.02, 0.396, 0.28]
        - type: box
          dimensions: [0.336, 0.02, 0.28]
        - type: box
          dimensions: [0.336, 0.02, 0.28]
        - type: box
          dimensions: [0.02, 0.095, 0.28]
        - type: box
          dimensions: [0.02, 0.026, 0.28]
        - type: box
          dimensions: [0.02, 0.236, 0.062]
        - type: box
          dimensions: [0.02, 0.236, 0.025]
      primitive_poses:
        - position: {x: 0.599, y: 0.183, z: 0.3}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.599, y: 0.183, z: 0.599}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.767, y: 0.183, z: 0.449}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.589, y: -0.006, z: 0.449}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.589, y: 0.371, z: 0.449}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.431, y: 0.052, z: 0.449}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.431, y: 0.348, z: 0.449}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.431, y: 0.217, z: 0.341}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.431, y: 0.217, z: 0.577}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
