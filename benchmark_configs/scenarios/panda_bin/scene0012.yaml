name: panda_bin_0012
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
          dimensions: [0.53, 0.418, 0.05]
      primitive_poses:
        - position: {x: 0.502, y: 0.188, z: 0.0}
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
          dimensions: [0.46, 0.348, 0.015]
        - type: box
          dimensions: [0.015, 0.348, 0.271]
        - type: box
          dimensions: [0.015, 0.348, 0.271]
        - type: box
          dimensions: [0.43, 0.015, 0.271]
        - type: box
          dimensions: [0.43, 0.015, 0.271]
      primitive_poses:
        - position: {x: 0.502, y: 0.188, z: 0.033}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.279, y: 0.188, z: 0.176}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.724, y: 0.188, z: 0.176}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.502, y: 0.022, z: 0.176}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.502, y: 0.355, z: 0.176}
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
          dimensions: [0.061, 0.048, 0.037]
      primitive_poses:
        - position: {x: 0.498, y: 0.265, z: 0.059}
          orientation: {x: 0.0, y: 0.0, z: -0.4662083594486727, w: 0.8846749491085283}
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
          dimensions: [0.075, 0.074, 0.047]
      primitive_poses:
        - position: {x: 0.439, y: 0.08, z: 0.064}
          orientation: {x: 0.0, y: 0.0, z: -0.32829692364261664, w: 0.9445745761594444}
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
          dimensions: [0.058, 0.061, 0.062]
      primitive_poses:
        - position: {x: 0.6, y: 0.153, z: 0.071}
          orientation: {x: 0.0, y: 0.0, z: -0.30077006112902743, w: 0.953696686755512}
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
          dimensions: [0.073, 0.078, 0.03]
      primitive_poses:
        - position: {x: 0.475, y: 0.222, z: 0.055}
          orientation: {x: 0.0, y: 0.0, z: 0.373240969457664, w: 0.9277344332934415}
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
          dimensions: [0.085, 0.077, 0.048]
      primitive_poses:
        - position: {x: 0.558, y: 0.232, z: 0.064}
          orientation: {x: 0.0, y: 0.0, z: -0.30077006112902743, w: 0.953696686755512}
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
          dimensions: [0.06, 0.06, 0.711]
      primitive_poses:
        - position: {x: 0.379, y: -0.47, z: 0.126}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.379, y: -0.47, z: -0.245}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
