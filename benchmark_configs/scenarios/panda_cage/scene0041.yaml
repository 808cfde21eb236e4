name: panda_cage_0041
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
          dimensions: [0.1, 0.1, 0.283]
      primitive_poses:
        - position: {x: 0.522, y: 0.206, z: 0.142}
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
          dimensions: [0.395, 0.451, 0.02]
        - type: box
          dimensions: [0.395, 0.451, 0.02]
        - type: box
          dimensions: [0.02, 0.451, 0.315]
        - type: box
          dimensions: [0.375, 0.02, 0.315]
        - type: box
          dimensions: [0.375, 0.02, 0.315]
        - type: box
          dimensions: [0.02, 0.035, 0.315]
        - type: box
          dimensions: [0.02, 0.079, 0.315]
        - type: box
          dimensions: [0.02, 0.297, 0.023]
        - type: box
          dimensions: [0.02, 0.297, 0.025]
      primitive_poses:
        - position: {x: 0.522, y: 0.206, z: 0.293}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.522, y: 0.206, z: 0.628}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.709, y: 0.206, z: 0.461}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.512, y: -0.01, z: 0.461}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.512, y: 0.421, z: 0.461}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.334, y: 0.018, z: 0.461}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.334, y: 0.372, z: 0.461}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.334, y: 0.184, z: 0.315}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.334, y: 0.184, z: 0.606}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
