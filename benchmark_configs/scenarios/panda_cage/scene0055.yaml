name: panda_cage_0055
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
          dimensions: [0.1, 0.1, 0.279]
      primitive_poses:
        - position: {x: 0.62, y: -0.134, z: 0.139}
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
          dimensions: [0.404, 0.369, 0.02]
        - type: box
          dimensions: [0.404, 0.369, 0.02]
        - type: box
          dimensions: [0.02, 0.369, 0.283]
        - type: box
          dimensions: [0.384, 0.02, 0.283]
        - type: box
          dimensions: [0.384, 0.02, 0.283]
        - type: box
          dimensions: [0.02, 0.038, 0.283]
        - type: box
          dimensions: [0.02, 0.032, 0.283]
        - type: box
          dimensions: [0.02, 0.258, 0.025]
        - type: box
          dimensions: [0.02, 0.258, 0.044]
      primitive_poses:
        - position: {x: 0.62, y: -0.134, z: 0.289}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.62, y: -0.134, z: 0.592}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.812, y: -0.134, z: 0.44}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.61, y: -0.308, z: 0.44}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.61, y: 0.041, z: 0.44}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.428, y: -0.279, z: 0.44}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.428, y: 0.014, z: 0.44}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.428, y: -0.131, z: 0.311}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.428, y: -0.131, z: 0.56}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
