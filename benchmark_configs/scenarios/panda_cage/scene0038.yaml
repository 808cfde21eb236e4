name: panda_cage_0038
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
          dimensions: [0.1, 0.1, 0.249]
      primitive_poses:
        - position: {x: 0.508, y: 0.218, z: 0.124}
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
          dimensions: [0.375, 0.457, 0.02]
        - type: box
          dimensions: [0.375, 0.457, 0.02]
        - type: box
          dimensions: [0.02, 0.457, 0.303]
        - type: box
          dimensions: [0.355, 0.02, 0.303]
        - type: box
          dimensions: [0.355, 0.02, 0.303]
        - type: box
          dimensions: [0.02, 0.068, 0.303]
        - type: box
          dimensions: [0.02, 0.061, 0.303]
        - type: box
          dimensions: [0.02, 0.288, 0.034]
        - type: box
          dimensions: [0.02, 0.288, 0.024]
      primitive_poses:
        - position: {x: 0.508, y: 0.218, z: 0.259}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.508, y: 0.218, z: 0.582}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.685, y: 0.218, z: 0.421}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.498, y: -0.001, z: 0.421}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.498, y: 0.436, z: 0.421}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.331, y: 0.043, z: 0.421}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.331, y: 0.396, z: 0.421}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.331, y: 0.221, z: 0.286}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.331, y: 0.221, z: 0.561}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
