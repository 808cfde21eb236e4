name: panda_cage_0089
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
          dimensions: [0.1, 0.1, 0.248]
      primitive_poses:
        - position: {x: 0.605, y: 0.014, z: 0.124}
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
          dimensions: [0.349, 0.489, 0.02]
        - type: box
          dimensions: [0.349, 0.489, 0.02]
        - type: box
          dimensions: [0.02, 0.489, 0.316]
        - type: box
          dimensions: [0.329, 0.02, 0.316]
        - type: box
          dimensions: [0.329, 0.02, 0.316]
        - type: box
          dimensions: [0.02, 0.097, 0.316]
        - type: box
          dimensions: [0.02, 0.032, 0.316]
        - type: box
          dimensions: [0.02, 0.321, 0.022]
        - type: box
          dimensions: [0.02, 0.321, 0.02]
      primitive_poses:
        - position: {x: 0.605, y: 0.014, z: 0.258}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.605, y: 0.014, z: 0.594}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.769, y: 0.014, z: 0.426}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.595, y: -0.221, z: 0.426}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.595, y: 0.249, z: 0.426}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.44, y: -0.162, z: 0.426}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.44, y: 0.223, z: 0.426}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.44, y: 0.047, z: 0.279}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.44, y: 0.047, z: 0.574}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
