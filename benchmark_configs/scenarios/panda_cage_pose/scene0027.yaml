name: panda_cage_0027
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
          dimensions: [0.1, 0.1, 0.144]
      primitive_poses:
        - position: {x: 0.527, y: 0.245, z: 0.072}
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
          dimensions: [0.401, 0.434, 0.02]
        - type: box
          dimensions: [0.401, 0.434, 0.02]
        - type: box
          dimensions: [0.02, 0.434, 0.342]
        - type: box
          dimensions: [0.381, 0.02, 0.342]
        - type: box
          dimensions: [0.381, 0.02, 0.342]
        - type: box
          dimensions: [0.02, 0.059, 0.342]
        - type: box
          dimensions: [0.02, 0.03, 0.342]
        - type: box
          dimensions: [0.02, 0.305, 0.044]
        - type: box
          dimensions: [0.02, 0.305, 0.037]
      primitive_poses:
        - position: {x: 0.527, y: 0.245, z: 0.154}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.527, y: 0.245, z: 0.516}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.717, y: 0.245, z: 0.335}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.517, y: 0.038, z: 0.335}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.517, y: 0.452, z: 0.335}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.336, y: 0.077, z: 0.335}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.336, y: 0.427, z: 0.335}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.336, y: 0.259, z: 0.185}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.336, y: 0.259, z: 0.487}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
