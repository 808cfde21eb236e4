name: panda_cage_0056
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
          dimensions: [0.1, 0.1, 0.303]
      primitive_poses:
        - position: {x: 0.56, y: -0.101, z: 0.151}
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
          dimensions: [0.4, 0.44, 0.02]
        - type: box
          dimensions: [0.4, 0.44, 0.02]
        - type: box
          dimensions: [0.02, 0.44, 0.343]
        - type: box
          dimensions: [0.38, 0.02, 0.343]
        - type: box
          dimensions: [0.38, 0.02, 0.343]
        - type: box
          dimensions: [0.02, 0.064, 0.343]
        - type: box
          dimensions: [0.02, 0.023, 0.343]
        - type: box
          dimensions: [0.02, 0.313, 0.021]
        - type: box
          dimensions: [0.02, 0.313, 0.053]
      primitive_poses:
        - position: {x: 0.56, y: -0.101, z: 0.313}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.56, y: -0.101, z: 0.676}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.75, y: -0.101, z: 0.494}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.55, y: -0.31, z: 0.494}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.55, y: 0.109, z: 0.494}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.37, y: -0.269, z: 0.494}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.37, y: 0.088, z: 0.494}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.37, y: -0.08, z: 0.334}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.37, y: -0.08, z: 0.639}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
