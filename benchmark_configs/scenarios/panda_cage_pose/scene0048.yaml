name: panda_cage_0048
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
          dimensions: [0.1, 0.1, 0.237]
      primitive_poses:
        - position: {x: 0.596, y: 0.028, z: 0.119}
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
          dimensions: [0.371, 0.411, 0.02]
        - type: box
          dimensions: [0.371, 0.411, 0.02]
        - type: box
          dimensions: [0.02, 0.411, 0.312]
        - type: box
          dimensions: [0.351, 0.02, 0.312]
        - type: box
          dimensions: [0.351, 0.02, 0.312]
        - type: box
          dimensions: [0.02, 0.02, 0.312]
        - type: box
          dimensions: [0.02, 0.021, 0.312]
        - type: box
          dimensions: [0.02, 0.331, 0.024]
        - type: box
          dimensions: [0.02, 0.331, 0.025]
      primitive_poses:
        - position: {x: 0.596, y: 0.028, z: 0.247}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.596, y: 0.028, z: 0.58}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.772, y: 0.028, z: 0.414}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.586, y: -0.168, z: 0.414}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.586, y: 0.223, z: 0.414}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.421, y: -0.148, z: 0.414}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.421, y: 0.203, z: 0.414}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.421, y: 0.028, z: 0.269}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.421, y: 0.028, z: 0.557}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
