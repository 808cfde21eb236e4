name: panda_cage_0060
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
          dimensions: [0.1, 0.1, 0.208]
      primitive_poses:
        - position: {x: 0.552, y: -0.247, z: 0.104}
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
          dimensions: [0.346, 0.449, 0.02]
        - type: box
          dimensions: [0.346, 0.449, 0.02]
        - type: box
          dimensions: [0.02, 0.449, 0.354]
        - type: box
          dimensions: [0.326, 0.02, 0.354]
        - type: box
          dimensions: [0.326, 0.02, 0.354]
        - type: box
          dimensions: [0.02, 0.033, 0.354]
        - type: box
          dimensions: [0.02, 0.044, 0.354]
        - type: box
          dimensions: [0.02, 0.332, 0.034]
        - type: box
          dimensions: [0.02, 0.332, 0.073]
      primitive_poses:
        - position: {x: 0.552, y: -0.247, z: 0.218}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.552, y: -0.247, z: 0.592}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.715, y: -0.247, z: 0.405}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.542, y: -0.462, z: 0.405}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.542, y: -0.033, z: 0.405}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.388, y: -0.435, z: 0.405}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.388, y: -0.065, z: 0.405}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.388, y: -0.252, z: 0.245}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.388, y: -0.252, z: 0.545}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
