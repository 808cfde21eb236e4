name: panda_cage_0067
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
          dimensions: [0.1, 0.1, 0.172]
      primitive_poses:
        - position: {x: 0.563, y: -0.088, z: 0.086}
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
          dimensions: [0.385, 0.447, 0.02]
        - type: box
          dimensions: [0.385, 0.447, 0.02]
        - type: box
          dimensions: [0.02, 0.447, 0.348]
        - type: box
          dimensions: [0.365, 0.02, 0.348]
        - type: box
          dimensions: [0.365, 0.02, 0.348]
        - type: box
          dimensions: [0.02, 0.028, 0.348]
        - type: box
          dimensions: [0.02, 0.047, 0.348]
        - type: box
          dimensions: [0.02, 0.332, 0.042]
        - type: box
          dimensions: [0.02, 0.332, 0.028]
      primitive_poses:
        - position: {x: 0.563, y: -0.088, z: 0.182}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.563, y: -0.088, z: 0.551}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.745, y: -0.088, z: 0.367}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.553, y: -0.301, z: 0.367}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.553, y: 0.125, z: 0.367}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.38, y: -0.277, z: 0.367}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.38, y: 0.092, z: 0.367}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.38, y: -0.097, z: 0.213}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.38, y: -0.097, z: 0.527}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
