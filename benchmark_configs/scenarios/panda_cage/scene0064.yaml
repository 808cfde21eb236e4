name: panda_cage_0064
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
          dimensions: [0.1, 0.1, 0.263]
      primitive_poses:
        - position: {x: 0.616, y: 0.045, z: 0.132}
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
          dimensions: [0.347, 0.418, 0.02]
        - type: box
          dimensions: [0.347, 0.418, 0.02]
        - type: box
          dimensions: [0.02, 0.418, 0.311]
        - type: box
          dimensions: [0.327, 0.02, 0.311]
        - type: box
          dimensions: [0.327, 0.02, 0.311]
        - type: box
          dimensions: [0.02, 0.051, 0.311]
        - type: box
          dimensions: [0.02, 0.042, 0.311]
        - type: box
          dimensions: [0.02, 0.285, 0.029]
        - type: box
          dimensions: [0.02, 0.285, 0.022]
      primitive_poses:
        - position: {x: 0.616, y: 0.045, z: 0.273}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.616, y: 0.045, z: 0.604}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.78, y: 0.045, z: 0.439}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.606, y: -0.154, z: 0.439}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.606, y: 0.245, z: 0.439}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.453, y: -0.118, z: 0.439}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.453, y: 0.214, z: 0.439}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.453, y: 0.05, z: 0.298}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.453, y: 0.05, z: 0.584}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
