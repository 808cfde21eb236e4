name: panda_cage_0039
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
          dimensions: [0.1, 0.1, 0.255]
      primitive_poses:
        - position: {x: 0.518, y: -0.118, z: 0.128}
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
          dimensions: [0.393, 0.489, 0.02]
        - type: box
          dimensions: [0.393, 0.489, 0.02]
        - type: box
          dimensions: [0.02, 0.489, 0.349]
        - type: box
          dimensions: [0.373, 0.02, 0.349]
        - type: box
          dimensions: [0.373, 0.02, 0.349]
        - type: box
          dimensions: [0.02, 0.063, 0.349]
        - type: box
          dimensions: [0.02, 0.05, 0.349]
        - type: box
          dimensions: [0.02, 0.336, 0.032]
        - type: box
          dimensions: [0.02, 0.336, 0.063]
      primitive_poses:
        - position: {x: 0.518, y: -0.118, z: 0.265}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.518, y: -0.118, z: 0.634}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.704, y: -0.118, z: 0.45}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.508, y: -0.352, z: 0.45}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.508, y: 0.117, z: 0.45}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.332, y: -0.311, z: 0.45}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.332, y: 0.082, z: 0.45}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.332, y: -0.112, z: 0.292}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.332, y: -0.112, z: 0.593}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
