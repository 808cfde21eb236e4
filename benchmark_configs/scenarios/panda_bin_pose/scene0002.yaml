name: panda_bin_0002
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
          dimensions: [0.531, 0.535, 0.05]
      primitive_poses:
        - position: {x: 0.554, y: 0.103, z: -0.028}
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
          dimensions: [0.461, 0.465, 0.015]
        - type: box
          dimensions: [0.015, 0.465, 0.298]
        - type: box
          dimensions: [0.015, 0.465, 0.298]
        - type: box
          dimensions: [0.431, 0.015, 0.298]
        - type: box
          dimensions: [0.431, 0.015, 0.298]
      primitive_poses:
        - position: {x: 0.554, y: 0.103, z: 0.005}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.331, y: 0.103, z: 0.162}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.777, y: 0.103, z: 0.162}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.554, y: -0.122, z: 0.162}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.554, y: 0.327, z: 0.162}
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
          dimensions: [0.067, 0.052, 0.036]
      primitive_poses:
        - position: {x: 0.424, y: 0.098, z: 0.03}
          orientation: {x: 0.0, y: 0.0, z: 0.5387898780831218, w: 0.8424401861706116}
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
          dimensions: [0.084, 0.064, 0.061]
      primitive_poses:
        - position: {x: 0.562, y: 0.192, z: 0.043}
          orientation: {x: 0.0, y: 0.0, z: 0.6162719075445703, w: 0.7875334506999538}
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
          dimensions: [0.078, 0.047, 0.05]
      primitive_poses:
        - position: {x: 0.588, y: -0.053, z: 0.038}
          orientation: {x: 0.0, y: 0.0, z: 0.5769585222853968, w: 0.8167734469008229}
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
          dimensions: [0.086, 0.088, 0.032]
      primitive_poses:
        - position: {x: 0.442, y: 0.22, z: 0.028}
          orientation: {x: 0.0, y: 0.0, z: 0.2177416470978329, w: 0.9760064421504209}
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
          dimensions: [0.06, 0.06, 0.665]
      primitive_poses:
        - position: {x: 0.477, y: -0.471, z: 0.08}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.477, y: -0.471, z: -0.267}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
