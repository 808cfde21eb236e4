name: panda_cage_0044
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
          dimensions: [0.1, 0.1, 0.151]
      primitive_poses:
        - position: {x: 0.608, y: -0.211, z: 0.076}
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
          dimensions: [0.412, 0.348, 0.02]
        - type: box
          dimensions: [0.412, 0.348, 0.02]
        - type: box
          dimensions: [0.02, 0.348, 0.317]
        - type: box
          dimensions: [0.392, 0.02, 0.317]
        - type: box
          dimensions: [0.392, 0.02, 0.317]
        - type: box
          dimensions: [0.02, 0.022, 0.317]
        - type: box
          dimensions: [0.02, 0.031, 0.317]
        - type: box
          dimensions: [0.02, 0.255, 0.053]
        - type: box
          dimensions: [0.02, 0.255, 0.037]
      primitive_poses:
        - position: {x: 0.608, y: -0.211, z: 0.161}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.608, y: -0.211, z: 0.499}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.805, y: -0.211, z: 0.33}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.598, y: -0.375, z: 0.33}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.598, y: -0.047, z: 0.33}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.412, y: -0.354, z: 0.33}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.412, y: -0.072, z: 0.33}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.412, y: -0.215, z: 0.198}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.412, y: -0.215, z: 0.47}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
