name: panda_cage_0012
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
          dimensions: [0.1, 0.1, 0.211]
      primitive_poses:
        - position: {x: 0.584, y: 0.237, z: 0.106}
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
          dimensions: [0.382, 0.451, 0.02]
        - type: box
          dimensions: [0.382, 0.451, 0.02]
        - type: box
          dimensions: [0.02, 0.451, 0.312]
        - type: box
          dimensions: [0.362, 0.02, 0.312]
        - type: box
          dimensions: [0.362, 0.02, 0.312]
        - type: box
          dimensions: [0.02, 0.071, 0.312]
        - type: box
          dimensions: [0.02, 0.054, 0.312]
        - type: box
          dimensions: [0.02, 0.286, 0.021]
        - type: box
          dimensions: [0.02, 0.286, 0.021]
      primitive_poses:
        - position: {x: 0.584, y: 0.237, z: 0.221}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.584, y: 0.237, z: 0.554}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.765, y: 0.237, z: 0.387}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.574, y: 0.021, z: 0.387}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.574, y: 0.452, z: 0.387}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.403, y: 0.067, z: 0.387}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.403, y: 0.415, z: 0.387}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.403, y: 0.245, z: 0.242}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.403, y: 0.245, z: 0.533}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
