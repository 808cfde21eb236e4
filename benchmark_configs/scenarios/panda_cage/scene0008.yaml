name: panda_cage_0008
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
          dimensions: [0.1, 0.1, 0.218]
      primitive_poses:
        - position: {x: 0.517, y: 0.192, z: 0.109}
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
          dimensions: [0.363, 0.45, 0.02]
        - type: box
          dimensions: [0.363, 0.45, 0.02]
        - type: box
          dimensions: [0.02, 0.45, 0.325]
        - type: box
          dimensions: [0.343, 0.02, 0.325]
        - type: box
          dimensions: [0.343, 0.02, 0.325]
        - type: box
          dimensions: [0.02, 0.03, 0.325]
        - type: box
          dimensions: [0.02, 0.048, 0.325]
        - type: box
          dimensions: [0.02, 0.331, 0.029]
        - type: box
          dimensions: [0.02, 0.331, 0.039]
      primitive_poses:
        - position: {x: 0.517, y: 0.192, z: 0.228}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.517, y: 0.192, z: 0.573}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.689, y: 0.192, z: 0.401}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.507, y: -0.023, z: 0.401}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.507, y: 0.407, z: 0.401}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.346, y: 0.002, z: 0.401}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.346, y: 0.373, z: 0.401}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.346, y: 0.183, z: 0.252}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.346, y: 0.183, z: 0.544}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
