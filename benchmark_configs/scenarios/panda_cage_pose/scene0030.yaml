name: panda_cage_0030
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
          dimensions: [0.1, 0.1, 0.207]
      primitive_poses:
        - position: {x: 0.504, y: -0.237, z: 0.104}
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
          dimensions: [0.396, 0.418, 0.02]
        - type: box
          dimensions: [0.396, 0.418, 0.02]
        - type: box
          dimensions: [0.02, 0.418, 0.336]
        - type: box
          dimensions: [0.376, 0.02, 0.336]
        - type: box
          dimensions: [0.376, 0.02, 0.336]
        - type: box
          dimensions: [0.02, 0.021, 0.336]
        - type: box
          dimensions: [0.02, 0.024, 0.336]
        - type: box
          dimensions: [0.02, 0.333, 0.026]
        - type: box
          dimensions: [0.02, 0.333, 0.032]
      primitive_poses:
        - position: {x: 0.504, y: -0.237, z: 0.217}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.504, y: -0.237, z: 0.574}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.692, y: -0.237, z: 0.395}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.494, y: -0.436, z: 0.395}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.494, y: -0.038, z: 0.395}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.316, y: -0.416, z: 0.395}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.316, y: -0.06, z: 0.395}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.316, y: -0.239, z: 0.24}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.316, y: -0.239, z: 0.547}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
