name: panda_cage_0070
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
          dimensions: [0.1, 0.1, 0.262]
      primitive_poses:
        - position: {x: 0.568, y: 0.237, z: 0.131}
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
          dimensions: [0.383, 0.5, 0.02]
        - type: box
          dimensions: [0.383, 0.5, 0.02]
        - type: box
          dimensions: [0.02, 0.5, 0.341]
        - type: box
          dimensions: [0.363, 0.02, 0.341]
        - type: box
          dimensions: [0.363, 0.02, 0.341]
        - type: box
          dimensions: [0.02, 0.059, 0.341]
        - type: box
          dimensions: [0.02, 0.115, 0.341]
        - type: box
          dimensions: [0.02, 0.286, 0.02]
        - type: box
          dimensions: [0.02, 0.286, 0.093]
      primitive_poses:
        - position: {x: 0.568, y: 0.237, z: 0.272}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.568, y: 0.237, z: 0.633}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.75, y: 0.237, z: 0.452}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.558, y: -0.003, z: 0.452}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.558, y: 0.477, z: 0.452}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.387, y: 0.037, z: 0.452}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.387, y: 0.409, z: 0.452}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.387, y: 0.209, z: 0.292}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.387, y: 0.209, z: 0.577}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
