name: panda_cage_0081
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
          dimensions: [0.1, 0.1, 0.139]
      primitive_poses:
        - position: {x: 0.561, y: 0.159, z: 0.07}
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
          dimensions: [0.375, 0.466, 0.02]
        - type: box
          dimensions: [0.375, 0.466, 0.02]
        - type: box
          dimensions: [0.02, 0.466, 0.37]
        - type: box
          dimensions: [0.355, 0.02, 0.37]
        - type: box
          dimensions: [0.355, 0.02, 0.37]
        - type: box
          dimensions: [0.02, 0.039, 0.37]
        - type: box
          dimensions: [0.02, 0.051, 0.37]
        - type: box
          dimensions: [0.02, 0.336, 0.043]
        - type: box
          dimensions: [0.02, 0.336, 0.102]
      primitive_poses:
        - position: {x: 0.561, y: 0.159, z: 0.149}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.561, y: 0.159, z: 0.54}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.738, y: 0.159, z: 0.344}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.551, y: -0.064, z: 0.344}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.551, y: 0.382, z: 0.344}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.383, y: -0.035, z: 0.344}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.383, y: 0.346, z: 0.344}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.383, y: 0.153, z: 0.181}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.383, y: 0.153, z: 0.478}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
