name: panda_shelf_0005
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
          dimensions: [1.6, 1.6, 0.04]
      primitive_poses:
        - position: {x: 0.4, y: 0.0, z: -0.021}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: shelf
      header: {frame_id: panda_link0}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.336, 0.928, 0.02]
        - type: box
          dimensions: [0.336, 0.928, 0.02]
        - type: box
          dimensions: [0.336, 0.928, 0.02]
        - type: box
          dimensions: [0.336, 0.02, 0.736]
        - type: box
          dimensions: [0.336, 0.02, 0.736]
        - type: box
          dimensions: [0.02, 0.968, 0.736]
        - type: box
          dimensions: [0.336, 0.02, 0.566]
      primitive_poses:
        - position: {x: 0.708, y: 0.116, z: 0.14}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.708, y: 0.116, z: 0.433}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.708, y: 0.116, z: 0.726}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.708, y: -0.358, z: 0.368}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.708, y: 0.59, z: 0.368}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.886, y: 0.116, z: 0.368}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.708, y: 0.09, z: 0.433}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
