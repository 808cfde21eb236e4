name: panda_cage_0035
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
          dimensions: [0.1, 0.1, 0.153]
      primitive_poses:
        - position: {x: 0.506, y: -0.202, z: 0.076}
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
          dimensions: [0.411, 0.428, 0.02]
        - type: box
          dimensions: [0.411, 0.428, 0.02]
        - type: box
          dimensions: [0.02, 0.428, 0.337]
        - type: box
          dimensions: [0.391, 0.02, 0.337]
        - type: box
          dimensions: [0.391, 0.02, 0.337]
        - type: box
          dimensions: [0.02, 0.032, 0.337]
        - type: box
          dimensions: [0.02, 0.076, 0.337]
        - type: box
          dimensions: [0.02, 0.28, 0.044]
        - type: box
          dimensions: [0.02, 0.28, 0.034]
      primitive_poses:
        - position: {x: 0.506, y: -0.202, z: 0.163}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.506, y: -0.202, z: 0.52}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.701, y: -0.202, z: 0.341}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.496, y: -0.406, z: 0.341}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.496, y: 0.002, z: 0.341}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.311, y: -0.38, z: 0.341}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.311, y: -0.046, z: 0.341}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.311, y: -0.224, z: 0.195}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.311, y: -0.224, z: 0.493}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
