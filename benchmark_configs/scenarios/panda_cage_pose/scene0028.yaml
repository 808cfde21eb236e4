name: panda_cage_0028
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
          dimensions: [0.1, 0.1, 0.282]
      primitive_poses:
        - position: {x: 0.545, y: 0.202, z: 0.141}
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
          dimensions: [0.362, 0.451, 0.02]
        - type: box
          dimensions: [0.362, 0.451, 0.02]
        - type: box
          dimensions: [0.02, 0.451, 0.266]
        - type: box
          dimensions: [0.342, 0.02, 0.266]
        - type: box
          dimensions: [0.342, 0.02, 0.266]
        - type: box
          dimensions: [0.02, 0.121, 0.266]
        - type: box
          dimensions: [0.02, 0.029, 0.266]
        - type: box
          dimensions: [0.02, 0.26, 0.021]
        - type: box
          dimensions: [0.02, 0.26, 0.021]
      primitive_poses:
        - position: {x: 0.545, y: 0.202, z: 0.292}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.545, y: 0.202, z: 0.578}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.716, y: 0.202, z: 0.435}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.535, y: -0.013, z: 0.435}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.535, y: 0.417, z: 0.435}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.374, y: 0.057, z: 0.435}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.374, y: 0.393, z: 0.435}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.374, y: 0.248, z: 0.312}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.374, y: 0.248, z: 0.558}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
