name: panda_cage_0088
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
          dimensions: [0.1, 0.1, 0.131]
      primitive_poses:
        - position: {x: 0.605, y: 0.133, z: 0.065}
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
          dimensions: [0.361, 0.434, 0.02]
        - type: box
          dimensions: [0.361, 0.434, 0.02]
        - type: box
          dimensions: [0.02, 0.434, 0.349]
        - type: box
          dimensions: [0.341, 0.02, 0.349]
        - type: box
          dimensions: [0.341, 0.02, 0.349]
        - type: box
          dimensions: [0.02, 0.032, 0.349]
        - type: box
          dimensions: [0.02, 0.025, 0.349]
        - type: box
          dimensions: [0.02, 0.338, 0.059]
        - type: box
          dimensions: [0.02, 0.338, 0.025]
      primitive_poses:
        - position: {x: 0.605, y: 0.133, z: 0.141}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.605, y: 0.133, z: 0.509}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.775, y: 0.133, z: 0.325}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.595, y: -0.074, z: 0.325}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.595, y: 0.341, z: 0.325}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.434, y: -0.048, z: 0.325}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.434, y: 0.318, z: 0.325}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.434, y: 0.137, z: 0.18}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.434, y: 0.137, z: 0.487}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
