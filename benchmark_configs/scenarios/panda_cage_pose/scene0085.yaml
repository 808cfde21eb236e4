name: panda_cage_0085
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
          dimensions: [0.1, 0.1, 0.176]
      primitive_poses:
        - position: {x: 0.613, y: -0.2, z: 0.088}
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
          dimensions: [0.382, 0.408, 0.02]
        - type: box
          dimensions: [0.382, 0.408, 0.02]
        - type: box
          dimensions: [0.02, 0.408, 0.349]
        - type: box
          dimensions: [0.362, 0.02, 0.349]
        - type: box
          dimensions: [0.362, 0.02, 0.349]
        - type: box
          dimensions: [0.02, 0.032, 0.349]
        - type: box
          dimensions: [0.02, 0.032, 0.349]
        - type: box
          dimensions: [0.02, 0.304, 0.052]
        - type: box
          dimensions: [0.02, 0.304, 0.023]
      primitive_poses:
        - position: {x: 0.613, y: -0.2, z: 0.186}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.613, y: -0.2, z: 0.556}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.794, y: -0.2, z: 0.371}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.603, y: -0.394, z: 0.371}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.603, y: -0.006, z: 0.371}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.432, y: -0.368, z: 0.371}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.432, y: -0.032, z: 0.371}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.432, y: -0.2, z: 0.223}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.432, y: -0.2, z: 0.534}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
