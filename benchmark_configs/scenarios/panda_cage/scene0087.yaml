name: panda_cage_0087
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
          dimensions: [0.1, 0.1, 0.147]
      primitive_poses:
        - position: {x: 0.529, y: -0.234, z: 0.074}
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
          dimensions: [0.367, 0.455, 0.02]
        - type: box
          dimensions: [0.367, 0.455, 0.02]
        - type: box
          dimensions: [0.02, 0.455, 0.265]
        - type: box
          dimensions: [0.347, 0.02, 0.265]
        - type: box
          dimensions: [0.347, 0.02, 0.265]
        - type: box
          dimensions: [0.02, 0.085, 0.265]
        - type: box
          dimensions: [0.02, 0.061, 0.265]
        - type: box
          dimensions: [0.02, 0.269, 0.02]
        - type: box
          dimensions: [0.02, 0.269, 0.013]
      primitive_poses:
        - position: {x: 0.529, y: -0.234, z: 0.157}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.529, y: -0.234, z: 0.442}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.702, y: -0.234, z: 0.3}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.519, y: -0.451, z: 0.3}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.519, y: -0.016, z: 0.3}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.355, y: -0.399, z: 0.3}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.355, y: -0.057, z: 0.3}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.355, y: -0.222, z: 0.177}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.355, y: -0.222, z: 0.426}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
