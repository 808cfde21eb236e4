name: panda_bin_0044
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
          dimensions: [0.479, 0.501, 0.05]
      primitive_poses:
        - position: {x: 0.48, y: -0.209, z: -0.12}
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
          dimensions: [0.409, 0.431, 0.015]
        - type: box
          dimensions: [0.015, 0.431, 0.19]
        - type: box
          dimensions: [0.015, 0.431, 0.19]
        - type: box
          dimensions: [0.379, 0.015, 0.19]
        - type: box
          dimensions: [0.379, 0.015, 0.19]
      primitive_poses:
        - position: {x: 0.48, y: -0.209, z: -0.087}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.283, y: -0.209, z: 0.015}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.677, y: -0.209, z: 0.015}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.48, y: -0.417, z: 0.015}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.48, y: -0.002, z: 0.015}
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
          dimensions: [0.063, 0.056, 0.037]
      primitive_poses:
        - position: {x: 0.413, y: -0.179, z: -0.062}
          orientation: {x: 0.0, y: 0.0, z: 0.012499674481709789, w: 0.9999218760172474}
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
          dimensions: [0.077, 0.085, 0.03]
      primitive_poses:
        - position: {x: 0.429, y: -0.114, z: -0.065}
          orientation: {x: 0.0, y: 0.0, z: -0.10977830083717481, w: 0.9939560979566968}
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
          dimensions: [0.043, 0.071, 0.05]
      primitive_poses:
        - position: {x: 0.443, y: -0.205, z: -0.055}
          orientation: {x: 0.0, y: 0.0, z: -0.10779017041000746, w: 0.9941736665004669}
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
          dimensions: [0.046, 0.072, 0.033]
      primitive_poses:
        - position: {x: 0.373, y: -0.217, z: -0.063}
          orientation: {x: 0.0, y: 0.0, z: 0.07492970727274234, w: 0.9971888181122075}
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
          dimensions: [0.058, 0.042, 0.068]
      primitive_poses:
        - position: {x: 0.568, y: -0.34, z: -0.046}
          orientation: {x: 0.0, y: 0.0, z: -0.5307625039847544, w: 0.8475205981944235}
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
          dimensions: [0.06, 0.06, 0.77]
      primitive_poses:
        - position: {x: 0.376, y: 0.38, z: 0.185}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.376, y: 0.38, z: -0.215}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
