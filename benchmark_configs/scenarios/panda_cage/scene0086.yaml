name: panda_cage_0086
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
          dimensions: [0.1, 0.1, 0.169]
      primitive_poses:
        - position: {x: 0.504, y: 0.124, z: 0.084}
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
          dimensions: [0.368, 0.479, 0.02]
        - type: box
          dimensions: [0.368, 0.479, 0.02]
        - type: box
          dimensions: [0.02, 0.479, 0.378]
        - type: box
          dimensions: [0.348, 0.02, 0.378]
        - type: box
          dimensions: [0.348, 0.02, 0.378]
        - type: box
          dimensions: [0.02, 0.057, 0.378]
        - type: box
          dimensions: [0.02, 0.067, 0.378]
        - type: box
          dimensions: [0.02, 0.315, 0.026]
        - type: box
          dimensions: [0.02, 0.315, 0.109]
      primitive_poses:
        - position: {x: 0.504, y: 0.124, z: 0.179}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.504, y: 0.124, z: 0.577}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.679, y: 0.124, z: 0.378}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.494, y: -0.106, z: 0.378}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.494, y: 0.353, z: 0.378}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.33, y: -0.067, z: 0.378}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.33, y: 0.31, z: 0.378}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.33, y: 0.119, z: 0.202}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.33, y: 0.119, z: 0.512}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
