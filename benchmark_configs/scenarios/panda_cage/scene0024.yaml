name: panda_cage_0024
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
          dimensions: [0.1, 0.1, 0.178]
      primitive_poses:
        - position: {x: 0.588, y: 0.145, z: 0.089}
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
          dimensions: [0.387, 0.422, 0.02]
        - type: box
          dimensions: [0.387, 0.422, 0.02]
        - type: box
          dimensions: [0.02, 0.422, 0.33]
        - type: box
          dimensions: [0.367, 0.02, 0.33]
        - type: box
          dimensions: [0.367, 0.02, 0.33]
        - type: box
          dimensions: [0.02, 0.033, 0.33]
        - type: box
          dimensions: [0.02, 0.066, 0.33]
        - type: box
          dimensions: [0.02, 0.284, 0.035]
        - type: box
          dimensions: [0.02, 0.284, 0.05]
      primitive_poses:
        - position: {x: 0.588, y: 0.145, z: 0.188}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.588, y: 0.145, z: 0.538}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.772, y: 0.145, z: 0.363}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.578, y: -0.056, z: 0.363}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.578, y: 0.346, z: 0.363}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.405, y: -0.03, z: 0.363}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.405, y: 0.304, z: 0.363}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.405, y: 0.129, z: 0.216}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.405, y: 0.129, z: 0.503}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
