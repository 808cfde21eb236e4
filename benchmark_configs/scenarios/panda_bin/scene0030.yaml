name: panda_bin_0030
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
          dimensions: [0.517, 0.402, 0.05]
      primitive_poses:
        - position: {x: 0.58, y: 0.195, z: -0.048}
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
          dimensions: [0.447, 0.332, 0.015]
        - type: box
          dimensions: [0.015, 0.332, 0.296]
        - type: box
          dimensions: [0.015, 0.332, 0.296]
        - type: box
          dimensions: [0.417, 0.015, 0.296]
        - type: box
          dimensions: [0.417, 0.015, 0.296]
      primitive_poses:
        - position: {x: 0.58, y: 0.195, z: -0.015}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.364, y: 0.195, z: 0.141}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.795, y: 0.195, z: 0.141}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.58, y: 0.036, z: 0.141}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.58, y: 0.353, z: 0.141}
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
          dimensions: [0.077, 0.088, 0.031]
      primitive_poses:
        - position: {x: 0.446, y: 0.146, z: 0.008}
          orientation: {x: 0.0, y: 0.0, z: 0.644982207188685, w: 0.7641975872835586}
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
          dimensions: [0.046, 0.06, 0.061]
      primitive_poses:
        - position: {x: 0.43, y: 0.107, z: 0.023}
          orientation: {x: 0.0, y: 0.0, z: 0.5895486980364985, w: 0.8077328349420182}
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
          dimensions: [0.042, 0.048, 0.041]
      primitive_poses:
        - position: {x: 0.664, y: 0.156, z: 0.013}
          orientation: {x: 0.0, y: 0.0, z: 0.2381882656814967, w: 0.9712190021265239}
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
          dimensions: [0.073, 0.078, 0.063]
      primitive_poses:
        - position: {x: 0.438, y: 0.096, z: 0.024}
          orientation: {x: 0.0, y: 0.0, z: 0.6047882882050509, w: 0.796386292228843}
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
          dimensions: [0.047, 0.045, 0.065]
      primitive_poses:
        - position: {x: 0.458, y: 0.177, z: 0.025}
          orientation: {x: 0.0, y: 0.0, z: -0.03199453894628012, w: 0.9994880436891754}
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
          dimensions: [0.06, 0.06, 0.629]
      primitive_poses:
        - position: {x: 0.454, y: -0.42, z: 0.044}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.454, y: -0.42, z: -0.285}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
