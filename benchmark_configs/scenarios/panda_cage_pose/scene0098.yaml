name: panda_cage_0098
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
          dimensions: [0.1, 0.1, 0.174]
      primitive_poses:
        - position: {x: 0.57, y: -0.234, z: 0.087}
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
          dimensions: [0.349, 0.449, 0.02]
        - type: box
          dimensions: [0.349, 0.449, 0.02]
        - type: box
          dimensions: [0.02, 0.449, 0.373]
        - type: box
          dimensions: [0.329, 0.02, 0.373]
        - type: box
          dimensions: [0.329, 0.02, 0.373]
        - type: box
          dimensions: [0.02, 0.026, 0.373]
        - type: box
          dimensions: [0.02, 0.097, 0.373]
        - type: box
          dimensions: [0.02, 0.286, 0.058]
        - type: box
          dimensions: [0.02, 0.286, 0.056]
      primitive_poses:
        - position: {x: 0.57, y: -0.234, z: 0.184}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.57, y: -0.234, z: 0.576}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.734, y: -0.234, z: 0.38}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.56, y: -0.449, z: 0.38}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.56, y: -0.02, z: 0.38}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.405, y: -0.426, z: 0.38}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.405, y: -0.078, z: 0.38}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.405, y: -0.27, z: 0.222}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.405, y: -0.27, z: 0.539}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
