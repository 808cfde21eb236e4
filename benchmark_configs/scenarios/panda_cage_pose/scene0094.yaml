name: panda_cage_0094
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
          dimensions: [0.1, 0.1, 0.141]
      primitive_poses:
        - position: {x: 0.566, y: 0.137, z: 0.071}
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
          dimensions: [0.366, 0.409, 0.02]
        - type: box
          dimensions: [0.366, 0.409, 0.02]
        - type: box
          dimensions: [0.02, 0.409, 0.369]
        - type: box
          dimensions: [0.346, 0.02, 0.369]
        - type: box
          dimensions: [0.346, 0.02, 0.369]
        - type: box
          dimensions: [0.02, 0.023, 0.369]
        - type: box
          dimensions: [0.02, 0.035, 0.369]
        - type: box
          dimensions: [0.02, 0.311, 0.091]
        - type: box
          dimensions: [0.02, 0.311, 0.044]
      primitive_poses:
        - position: {x: 0.566, y: 0.137, z: 0.151}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.566, y: 0.137, z: 0.54}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.739, y: 0.137, z: 0.346}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.556, y: -0.058, z: 0.346}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.556, y: 0.331, z: 0.346}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.393, y: -0.036, z: 0.346}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.393, y: 0.304, z: 0.346}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.393, y: 0.131, z: 0.207}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.393, y: 0.131, z: 0.508}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
