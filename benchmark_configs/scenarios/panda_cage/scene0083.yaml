name: panda_cage_0083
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
          dimensions: [0.1, 0.1, 0.247]
      primitive_poses:
        - position: {x: 0.544, y: -0.117, z: 0.124}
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
          dimensions: [0.375, 0.412, 0.02]
        - type: box
          dimensions: [0.375, 0.412, 0.02]
        - type: box
          dimensions: [0.02, 0.412, 0.352]
        - type: box
          dimensions: [0.355, 0.02, 0.352]
        - type: box
          dimensions: [0.355, 0.02, 0.352]
        - type: box
          dimensions: [0.02, 0.057, 0.352]
        - type: box
          dimensions: [0.02, 0.033, 0.352]
        - type: box
          dimensions: [0.02, 0.283, 0.027]
        - type: box
          dimensions: [0.02, 0.283, 0.063]
      primitive_poses:
        - position: {x: 0.544, y: -0.117, z: 0.257}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.544, y: -0.117, z: 0.63}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.722, y: -0.117, z: 0.443}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.534, y: -0.313, z: 0.443}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.534, y: 0.079, z: 0.443}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.367, y: -0.275, z: 0.443}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.367, y: 0.053, z: 0.443}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.367, y: -0.105, z: 0.281}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.367, y: -0.105, z: 0.588}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
