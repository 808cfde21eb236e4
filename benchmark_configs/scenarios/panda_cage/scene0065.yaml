name: panda_cage_0065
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
          dimensions: [0.1, 0.1, 0.213]
      primitive_poses:
        - position: {x: 0.539, y: 0.166, z: 0.106}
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
          dimensions: [0.416, 0.483, 0.02]
        - type: box
          dimensions: [0.416, 0.483, 0.02]
        - type: box
          dimensions: [0.02, 0.483, 0.337]
        - type: box
          dimensions: [0.396, 0.02, 0.337]
        - type: box
          dimensions: [0.396, 0.02, 0.337]
        - type: box
          dimensions: [0.02, 0.041, 0.337]
        - type: box
          dimensions: [0.02, 0.072, 0.337]
        - type: box
          dimensions: [0.02, 0.33, 0.043]
        - type: box
          dimensions: [0.02, 0.33, 0.045]
      primitive_poses:
        - position: {x: 0.539, y: 0.166, z: 0.223}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.539, y: 0.166, z: 0.58}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.737, y: 0.166, z: 0.401}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.529, y: -0.065, z: 0.401}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.529, y: 0.398, z: 0.401}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.341, y: -0.035, z: 0.401}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.341, y: 0.352, z: 0.401}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.341, y: 0.151, z: 0.254}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.341, y: 0.151, z: 0.547}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
