name: panda_cage_0010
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
          dimensions: [0.1, 0.1, 0.186]
      primitive_poses:
        - position: {x: 0.612, y: -0.246, z: 0.093}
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
          dimensions: [0.39, 0.442, 0.02]
        - type: box
          dimensions: [0.39, 0.442, 0.02]
        - type: box
          dimensions: [0.02, 0.442, 0.305]
        - type: box
          dimensions: [0.37, 0.02, 0.305]
        - type: box
          dimensions: [0.37, 0.02, 0.305]
        - type: box
          dimensions: [0.02, 0.067, 0.305]
        - type: box
          dimensions: [0.02, 0.055, 0.305]
        - type: box
          dimensions: [0.02, 0.281, 0.02]
        - type: box
          dimensions: [0.02, 0.281, 0.052]
      primitive_poses:
        - position: {x: 0.612, y: -0.246, z: 0.196}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.612, y: -0.246, z: 0.522}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.797, y: -0.246, z: 0.359}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.602, y: -0.458, z: 0.359}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.602, y: -0.035, z: 0.359}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.427, y: -0.414, z: 0.359}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.427, y: -0.072, z: 0.359}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.427, y: -0.24, z: 0.217}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.427, y: -0.24, z: 0.486}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
