name: panda_cage_0031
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
          dimensions: [0.1, 0.1, 0.281]
      primitive_poses:
        - position: {x: 0.557, y: -0.002, z: 0.14}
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
          dimensions: [0.365, 0.422, 0.02]
        - type: box
          dimensions: [0.365, 0.422, 0.02]
        - type: box
          dimensions: [0.02, 0.422, 0.338]
        - type: box
          dimensions: [0.345, 0.02, 0.338]
        - type: box
          dimensions: [0.345, 0.02, 0.338]
        - type: box
          dimensions: [0.02, 0.026, 0.338]
        - type: box
          dimensions: [0.02, 0.033, 0.338]
        - type: box
          dimensions: [0.02, 0.324, 0.032]
        - type: box
          dimensions: [0.02, 0.324, 0.04]
      primitive_poses:
        - position: {x: 0.557, y: -0.002, z: 0.291}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.557, y: -0.002, z: 0.649}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.73, y: -0.002, z: 0.47}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.547, y: -0.203, z: 0.47}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.547, y: 0.199, z: 0.47}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.385, y: -0.18, z: 0.47}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.385, y: 0.173, z: 0.47}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.385, y: -0.006, z: 0.316}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.385, y: -0.006, z: 0.619}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
