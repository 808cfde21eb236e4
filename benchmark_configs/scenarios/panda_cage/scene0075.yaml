name: panda_cage_0075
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
          dimensions: [0.1, 0.1, 0.226]
      primitive_poses:
        - position: {x: 0.566, y: 0.215, z: 0.113}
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
          dimensions: [0.365, 0.408, 0.02]
        - type: box
          dimensions: [0.365, 0.408, 0.02]
        - type: box
          dimensions: [0.02, 0.408, 0.333]
        - type: box
          dimensions: [0.345, 0.02, 0.333]
        - type: box
          dimensions: [0.345, 0.02, 0.333]
        - type: box
          dimensions: [0.02, 0.024, 0.333]
        - type: box
          dimensions: [0.02, 0.023, 0.333]
        - type: box
          dimensions: [0.02, 0.321, 0.025]
        - type: box
          dimensions: [0.02, 0.321, 0.076]
      primitive_poses:
        - position: {x: 0.566, y: 0.215, z: 0.236}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.566, y: 0.215, z: 0.589}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.738, y: 0.215, z: 0.412}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.556, y: 0.021, z: 0.412}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.556, y: 0.409, z: 0.412}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.394, y: 0.043, z: 0.412}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.394, y: 0.388, z: 0.412}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.394, y: 0.216, z: 0.258}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.394, y: 0.216, z: 0.541}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
