name: panda_cage_0085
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
          dimensions: [0.1, 0.1, 0.215]
      primitive_poses:
        - position: {x: 0.523, y: -0.021, z: 0.107}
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
          dimensions: [0.401, 0.392, 0.02]
        - type: box
          dimensions: [0.401, 0.392, 0.02]
        - type: box
          dimensions: [0.02, 0.392, 0.315]
        - type: box
          dimensions: [0.381, 0.02, 0.315]
        - type: box
          dimensions: [0.381, 0.02, 0.315]
        - type: box
          dimensions: [0.02, 0.045, 0.315]
        - type: box
          dimensions: [0.02, 0.044, 0.315]
        - type: box
          dimensions: [0.02, 0.263, 0.064]
        - type: box
          dimensions: [0.02, 0.263, 0.035]
      primitive_poses:
        - position: {x: 0.523, y: -0.021, z: 0.225}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.523, y: -0.021, z: 0.559}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.713, y: -0.021, z: 0.392}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.513, y: -0.207, z: 0.392}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.513, y: 0.165, z: 0.392}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.332, y: -0.175, z: 0.392}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.332, y: 0.133, z: 0.392}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.332, y: -0.021, z: 0.267}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.332, y: -0.021, z: 0.532}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
