name: panda_cage_0003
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
          dimensions: [0.1, 0.1, 0.16]
      primitive_poses:
        - position: {x: 0.513, y: 0.194, z: 0.08}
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
          dimensions: [0.373, 0.441, 0.02]
        - type: box
          dimensions: [0.373, 0.441, 0.02]
        - type: box
          dimensions: [0.02, 0.441, 0.343]
        - type: box
          dimensions: [0.353, 0.02, 0.343]
        - type: box
          dimensions: [0.353, 0.02, 0.343]
        - type: box
          dimensions: [0.02, 0.062, 0.343]
        - type: box
          dimensions: [0.02, 0.021, 0.343]
        - type: box
          dimensions: [0.02, 0.318, 0.02]
        - type: box
          dimensions: [0.02, 0.318, 0.051]
      primitive_poses:
        - position: {x: 0.513, y: 0.194, z: 0.17}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.513, y: 0.194, z: 0.533}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.689, y: 0.194, z: 0.352}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.503, y: -0.016, z: 0.352}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.503, y: 0.405, z: 0.352}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.336, y: 0.025, z: 0.352}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.336, y: 0.384, z: 0.352}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.336, y: 0.214, z: 0.19}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.336, y: 0.214, z: 0.498}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
