name: panda_cage_0016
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
          dimensions: [0.1, 0.1, 0.213]
      primitive_poses:
        - position: {x: 0.564, y: 0.044, z: 0.107}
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
          dimensions: [0.392, 0.493, 0.02]
        - type: box
          dimensions: [0.392, 0.493, 0.02]
        - type: box
          dimensions: [0.02, 0.493, 0.339]
        - type: box
          dimensions: [0.372, 0.02, 0.339]
        - type: box
          dimensions: [0.372, 0.02, 0.339]
        - type: box
          dimensions: [0.02, 0.033, 0.339]
        - type: box
          dimensions: [0.02, 0.084, 0.339]
        - type: box
          dimensions: [0.02, 0.336, 0.035]
        - type: box
          dimensions: [0.02, 0.336, 0.04]
      primitive_poses:
        - position: {x: 0.564, y: 0.044, z: 0.223}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.564, y: 0.044, z: 0.582}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.75, y: 0.044, z: 0.403}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.554, y: -0.193, z: 0.403}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.554, y: 0.28, z: 0.403}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.378, y: -0.166, z: 0.403}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.378, y: 0.228, z: 0.403}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.378, y: 0.019, z: 0.251}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.378, y: 0.019, z: 0.552}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
