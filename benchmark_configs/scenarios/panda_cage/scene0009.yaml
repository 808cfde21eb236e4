name: panda_cage_0009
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
          dimensions: [0.1, 0.1, 0.13]
      primitive_poses:
        - position: {x: 0.572, y: -0.236, z: 0.065}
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
          dimensions: [0.4, 0.35, 0.02]
        - type: box
          dimensions: [0.4, 0.35, 0.02]
        - type: box
          dimensions: [0.02, 0.35, 0.268]
        - type: box
          dimensions: [0.38, 0.02, 0.268]
        - type: box
          dimensions: [0.38, 0.02, 0.268]
        - type: box
          dimensions: [0.02, 0.023, 0.268]
        - type: box
          dimensions: [0.02, 0.045, 0.268]
        - type: box
          dimensions: [0.02, 0.242, 0.023]
        - type: box
          dimensions: [0.02, 0.242, 0.031]
      primitive_poses:
        - position: {x: 0.572, y: -0.236, z: 0.14}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.572, y: -0.236, z: 0.428}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.762, y: -0.236, z: 0.284}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.562, y: -0.401, z: 0.284}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.562, y: -0.071, z: 0.284}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.382, y: -0.38, z: 0.284}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.382, y: -0.103, z: 0.284}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.382, y: -0.247, z: 0.162}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.382, y: -0.247, z: 0.402}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
