name: panda_cage_0093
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
        - position: {x: 0.559, y: -0.115, z: 0.072}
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
          dimensions: [0.408, 0.487, 0.02]
        - type: box
          dimensions: [0.408, 0.487, 0.02]
        - type: box
          dimensions: [0.02, 0.487, 0.312]
        - type: box
          dimensions: [0.388, 0.02, 0.312]
        - type: box
          dimensions: [0.388, 0.02, 0.312]
        - type: box
          dimensions: [0.02, 0.089, 0.312]
        - type: box
          dimensions: [0.02, 0.062, 0.312]
        - type: box
          dimensions: [0.02, 0.297, 0.023]
        - type: box
          dimensions: [0.02, 0.297, 0.022]
      primitive_poses:
        - position: {x: 0.559, y: -0.115, z: 0.154}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.559, y: -0.115, z: 0.486}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.753, y: -0.115, z: 0.32}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.549, y: -0.349, z: 0.32}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.549, y: 0.119, z: 0.32}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.364, y: -0.295, z: 0.32}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.364, y: 0.078, z: 0.32}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.364, y: -0.102, z: 0.176}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.364, y: -0.102, z: 0.465}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
