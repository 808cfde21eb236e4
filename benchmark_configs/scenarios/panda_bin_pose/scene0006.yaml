name: panda_bin_0006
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
          dimensions: [0.561, 0.543, 0.05]
      primitive_poses:
        - position: {x: 0.514, y: -0.31, z: -0.138}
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
          dimensions: [0.491, 0.473, 0.015]
        - type: box
          dimensions: [0.015, 0.473, 0.295]
        - type: box
          dimensions: [0.015, 0.473, 0.295]
        - type: box
          dimensions: [0.461, 0.015, 0.295]
        - type: box
          dimensions: [0.461, 0.015, 0.295]
      primitive_poses:
        - position: {x: 0.514, y: -0.31, z: -0.105}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.276, y: -0.31, z: 0.05}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.752, y: -0.31, z: 0.05}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.514, y: -0.539, z: 0.05}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.514, y: -0.081, z: 0.05}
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
          dimensions: [0.046, 0.059, 0.055]
      primitive_poses:
        - position: {x: 0.351, y: -0.414, z: -0.07}
          orientation: {x: 0.0, y: 0.0, z: 0.4816179945195305, w: 0.8763812568482883}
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
          dimensions: [0.061, 0.087, 0.041]
      primitive_poses:
        - position: {x: 0.433, y: -0.241, z: -0.078}
          orientation: {x: 0.0, y: 0.0, z: -0.11226284543662858, w: 0.9936785463792964}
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
          dimensions: [0.047, 0.053, 0.037]
      primitive_poses:
        - position: {x: 0.576, y: -0.435, z: -0.079}
          orientation: {x: 0.0, y: 0.0, z: -0.14993249931220168, w: 0.9886962352765366}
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
          dimensions: [0.069, 0.081, 0.047]
      primitive_poses:
        - position: {x: 0.597, y: -0.216, z: -0.074}
          orientation: {x: 0.0, y: 0.0, z: -0.2396448256766272, w: 0.97086062724081}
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
          dimensions: [0.06, 0.06, 0.717]
      primitive_poses:
        - position: {x: 0.378, y: 0.423, z: 0.132}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.378, y: 0.423, z: -0.242}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
