name: panda_bin_0034
fixed_frame_transforms:
  []
robot_state:
  joint_state:
    name: []
    position: []
world:
  collision_objects:
    - id: robot_pedestal
      header: {frame_id: panda_link0}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.22, 0.22, 0.599]
      primitive_poses:
        - position: {x: 0.0, y: 0.0, z: -0.301}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: bin_table
      header: {frame_id: panda_link0}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.465, 0.51, 0.05]
      primitive_poses:
        - position: {x: 0.513, y: -0.273, z: -0.064}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: bin
      header: {frame_id: panda_link0}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.395, 0.44, 0.015]
        - type: box
          dimensions: [0.015, 0.44, 0.195]
        - type: box
          dimensions: [0.015, 0.44, 0.195]
        - type: box
          dimensions: [0.365, 0.015, 0.195]
        - type: box
          dimensions: [0.365, 0.015, 0.195]
      primitive_poses:
        - position: {x: 0.513, y: -0.273, z: -0.032}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.323, y: -0.273, z: 0.073}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.704, y: -0.273, z: 0.073}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.513, y: -0.485, z: 0.073}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.513, y: -0.06, z: 0.073}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: part_0
      header: {frame_id: panda_link0}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.06, 0.064, 0.043]
      primitive_poses:
        - position: {x: 0.417, y: -0.359, z: -0.003}
          orientation: {x: 0.0, y: 0.0, z: -0.5273681845378189, w: 0.8496368623931551}
      meshes:
        []
      mesh_poses:
        []
    - id: part_1
      header: {frame_id: panda_link0}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.086, 0.044, 0.043]
      primitive_poses:
        - position: {x: 0.634, y: -0.292, z: -0.003}
          orientation: {x: 0.0, y: 0.0, z: 0.26432117842243014, w: 0.9644347124805172}
      meshes:
        []
      mesh_poses:
        []
    - id: part_2
      header: {frame_id: panda_link0}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.062, 0.054, 0.03]
      primitive_poses:
        - position: {x: 0.606, y: -0.2, z: -0.009}
          orientation: {x: 0.0, y: 0.0, z: 0.5987984374182153, w: 0.8008997636068472}
      meshes:
        []
      mesh_poses:
        []
    - id: part_3
      header: {frame_id: panda_link0}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.042, 0.06, 0.053]
      primitive_poses:
        - position: {x: 0.541, y: -0.146, z: 0.002}
          orientation: {x: 0.0, y: 0.0, z: -0.188367869272039, w: 0.9820985418102972}
      meshes:
        []
      mesh_poses:
        []
    - id: part_4
      header: {frame_id: panda_link0}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.084, 0.078, 0.048]
      primitive_poses:
        - position: {x: 0.619, y: -0.27, z: 0.0}
          orientation: {x: 0.0, y: 0.0, z: 0.5613366226052051, w: 0.8275875761042946}
      meshes:
        []
      mesh_poses:
        []
    - id: tray
      header: {frame_id: panda_link0}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.3, 0.24, 0.03]
        - type: box
          dimensions: [0.06, 0.06, 0.575]
      primitive_poses:
        - position: {x: 0.36, y: 0.424, z: -0.01}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.36, y: 0.424, z: -0.312}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
