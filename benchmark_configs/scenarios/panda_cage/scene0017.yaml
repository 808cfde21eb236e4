name: panda_cage_0017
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
          dimensions: [0.1, 0.1, 0.237]
      primitive_poses:
        - position: {x: 0.554, y: 0.122, z: 0.118}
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
          dimensions: [0.353, 0.456, 0.02]
        - type: box
          dimensions: [0.353, 0.456, 0.02]
        - type: box
          dimensions: [0.02, 0.456, 0.345]
        - type: box
          dimensions: [0.333, 0.02, 0.345]
        - type: box
          dimensions: [0.333, 0.02, 0.345]
        - type: box
          dimensions: [0.02, 0.102, 0.345]
        - type: box
          dimensions: [0.02, 0.025, 0.345]
        - type: box
          dimensions: [0.02, 0.289, 0.048]
        - type: box
          dimensions: [0.02, 0.289, 0.032]
      primitive_poses:
        - position: {x: 0.554, y: 0.122, z: 0.247}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.554, y: 0.122, z: 0.611}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.721, y: 0.122, z: 0.429}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.544, y: -0.095, z: 0.429}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.544, y: 0.34, z: 0.429}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.388, y: -0.034, z: 0.429}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.388, y: 0.318, z: 0.429}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.388, y: 0.161, z: 0.28}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.388, y: 0.161, z: 0.585}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
