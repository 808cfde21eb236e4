name: panda_bin_0016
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
          dimensions: [0.469, 0.538, 0.05]
      primitive_poses:
        - position: {x: 0.525, y: -0.126, z: 0.001}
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
          dimensions: [0.399, 0.468, 0.015]
        - type: box
          dimensions: [0.015, 0.468, 0.299]
        - type: box
          dimensions: [0.015, 0.468, 0.299]
        - type: box
          dimensions: [0.369, 0.015, 0.299]
        - type: box
          dimensions: [0.369, 0.015, 0.299]
      primitive_poses:
        - position: {x: 0.525, y: -0.126, z: 0.034}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.333, y: -0.126, z: 0.191}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.717, y: -0.126, z: 0.191}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.525, y: -0.353, z: 0.191}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.525, y: 0.1, z: 0.191}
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
          dimensions: [0.062, 0.05, 0.064]
      primitive_poses:
        - position: {x: 0.438, y: -0.038, z: 0.073}
          orientation: {x: 0.0, y: 0.0, z: 0.012999633836427429, w: 0.9999155011900349}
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
          dimensions: [0.059, 0.067, 0.035]
      primitive_poses:
        - position: {x: 0.505, y: -0.094, z: 0.058}
          orientation: {x: 0.0, y: 0.0, z: -0.10232061248960281, w: 0.9947514726099944}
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
          dimensions: [0.053, 0.042, 0.065]
      primitive_poses:
        - position: {x: 0.59, y: 0.018, z: 0.074}
          orientation: {x: 0.0, y: 0.0, z: -0.3079142601047671, w: 0.9514141098512959}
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
          dimensions: [0.077, 0.088, 0.043]
      primitive_poses:
        - position: {x: 0.455, y: 0.003, z: 0.062}
          orientation: {x: 0.0, y: 0.0, z: -0.15339201073499453, w: 0.9881654168420767}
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
          dimensions: [0.055, 0.071, 0.067]
      primitive_poses:
        - position: {x: 0.469, y: -0.157, z: 0.075}
          orientation: {x: 0.0, y: 0.0, z: -0.10729307012369815, w: 0.9942274373117206}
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
          dimensions: [0.06, 0.06, 0.571]
      primitive_poses:
        - position: {x: 0.389, y: 0.394, z: -0.014}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.389, y: 0.394, z: -0.315}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
