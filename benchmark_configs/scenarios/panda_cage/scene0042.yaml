name: panda_cage_0042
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
          dimensions: [0.1, 0.1, 0.299]
      primitive_poses:
        - position: {x: 0.528, y: 0.198, z: 0.15}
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
          dimensions: [0.375, 0.416, 0.02]
        - type: box
          dimensions: [0.375, 0.416, 0.02]
        - type: box
          dimensions: [0.02, 0.416, 0.362]
        - type: box
          dimensions: [0.355, 0.02, 0.362]
        - type: box
          dimensions: [0.355, 0.02, 0.362]
        - type: box
          dimensions: [0.02, 0.032, 0.362]
        - type: box
          dimensions: [0.02, 0.051, 0.362]
        - type: box
          dimensions: [0.02, 0.293, 0.083]
        - type: box
          dimensions: [0.02, 0.293, 0.031]
      primitive_poses:
        - position: {x: 0.528, y: 0.198, z: 0.309}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.528, y: 0.198, z: 0.691}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.705, y: 0.198, z: 0.5}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.518, y: 0.0, z: 0.5}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.518, y: 0.396, z: 0.5}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.35, y: 0.027, z: 0.5}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.35, y: 0.361, z: 0.5}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.35, y: 0.189, z: 0.361}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.35, y: 0.189, z: 0.666}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
