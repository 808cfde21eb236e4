name: panda_bin_0098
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
          dimensions: [0.58, 0.436, 0.05]
      primitive_poses:
        - position: {x: 0.532, y: 0.211, z: -0.097}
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
          dimensions: [0.51, 0.366, 0.015]
        - type: box
          dimensions: [0.015, 0.366, 0.233]
        - type: box
          dimensions: [0.015, 0.366, 0.233]
        - type: box
          dimensions: [0.48, 0.015, 0.233]
        - type: box
          dimensions: [0.48, 0.015, 0.233]
      primitive_poses:
        - position: {x: 0.532, y: 0.211, z: -0.064}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.284, y: 0.211, z: 0.06}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.779, y: 0.211, z: 0.06}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.532, y: 0.036, z: 0.06}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.532, y: 0.387, z: 0.06}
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
          dimensions: [0.085, 0.047, 0.059]
      primitive_poses:
        - position: {x: 0.464, y: 0.108, z: -0.027}
          orientation: {x: 0.0, y: 0.0, z: -0.6903697383231544, w: 0.7234567190977076}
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
          dimensions: [0.052, 0.083, 0.044]
      primitive_poses:
        - position: {x: 0.429, y: 0.316, z: -0.035}
          orientation: {x: 0.0, y: 0.0, z: 0.5197001977394362, w: 0.8543487019183624}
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
          dimensions: [0.044, 0.071, 0.069]
      primitive_poses:
        - position: {x: 0.679, y: 0.301, z: -0.022}
          orientation: {x: 0.0, y: 0.0, z: -0.6135117714331194, w: 0.7896855743351248}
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
          dimensions: [0.06, 0.06, 0.741]
      primitive_poses:
        - position: {x: 0.471, y: -0.454, z: 0.156}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.471, y: -0.454, z: -0.23}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
