name: panda_cage_0097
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
          dimensions: [0.1, 0.1, 0.251]
      primitive_poses:
        - position: {x: 0.519, y: 0.155, z: 0.126}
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
          dimensions: [0.351, 0.45, 0.02]
        - type: box
          dimensions: [0.351, 0.45, 0.02]
        - type: box
          dimensions: [0.02, 0.45, 0.342]
        - type: box
          dimensions: [0.331, 0.02, 0.342]
        - type: box
          dimensions: [0.331, 0.02, 0.342]
        - type: box
          dimensions: [0.02, 0.034, 0.342]
        - type: box
          dimensions: [0.02, 0.087, 0.342]
        - type: box
          dimensions: [0.02, 0.29, 0.076]
        - type: box
          dimensions: [0.02, 0.29, 0.021]
      primitive_poses:
        - position: {x: 0.519, y: 0.155, z: 0.261}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.519, y: 0.155, z: 0.623}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.684, y: 0.155, z: 0.442}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.509, y: -0.06, z: 0.442}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.509, y: 0.37, z: 0.442}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.353, y: -0.033, z: 0.442}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.353, y: 0.317, z: 0.442}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.353, y: 0.129, z: 0.31}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.353, y: 0.129, z: 0.603}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
