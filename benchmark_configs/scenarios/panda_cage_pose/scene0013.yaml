name: panda_cage_0013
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
          dimensions: [0.1, 0.1, 0.27]
      primitive_poses:
        - position: {x: 0.542, y: 0.198, z: 0.135}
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
          dimensions: [0.353, 0.44, 0.02]
        - type: box
          dimensions: [0.353, 0.44, 0.02]
        - type: box
          dimensions: [0.02, 0.44, 0.322]
        - type: box
          dimensions: [0.333, 0.02, 0.322]
        - type: box
          dimensions: [0.333, 0.02, 0.322]
        - type: box
          dimensions: [0.02, 0.021, 0.322]
        - type: box
          dimensions: [0.02, 0.064, 0.322]
        - type: box
          dimensions: [0.02, 0.315, 0.041]
        - type: box
          dimensions: [0.02, 0.315, 0.039]
      primitive_poses:
        - position: {x: 0.542, y: 0.198, z: 0.28}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.542, y: 0.198, z: 0.622}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.708, y: 0.198, z: 0.451}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.532, y: -0.012, z: 0.451}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.532, y: 0.408, z: 0.451}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.375, y: 0.009, z: 0.451}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.375, y: 0.366, z: 0.451}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.375, y: 0.177, z: 0.311}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.375, y: 0.177, z: 0.593}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
