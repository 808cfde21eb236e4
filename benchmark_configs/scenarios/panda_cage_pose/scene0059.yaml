name: panda_cage_0059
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
          dimensions: [0.1, 0.1, 0.315]
      primitive_poses:
        - position: {x: 0.533, y: -0.142, z: 0.158}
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
          dimensions: [0.417, 0.445, 0.02]
        - type: box
          dimensions: [0.417, 0.445, 0.02]
        - type: box
          dimensions: [0.02, 0.445, 0.354]
        - type: box
          dimensions: [0.397, 0.02, 0.354]
        - type: box
          dimensions: [0.397, 0.02, 0.354]
        - type: box
          dimensions: [0.02, 0.08, 0.354]
        - type: box
          dimensions: [0.02, 0.025, 0.354]
        - type: box
          dimensions: [0.02, 0.3, 0.108]
        - type: box
          dimensions: [0.02, 0.3, 0.024]
      primitive_poses:
        - position: {x: 0.533, y: -0.142, z: 0.325}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.533, y: -0.142, z: 0.7}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.732, y: -0.142, z: 0.513}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.523, y: -0.354, z: 0.513}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.523, y: 0.071, z: 0.513}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.334, y: -0.304, z: 0.513}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.334, y: 0.048, z: 0.513}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.334, y: -0.114, z: 0.39}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.334, y: -0.114, z: 0.678}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
