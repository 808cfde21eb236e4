name: panda_bin_0086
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
          dimensions: [0.554, 0.422, 0.05]
      primitive_poses:
        - position: {x: 0.494, y: 0.307, z: -0.054}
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
          dimensions: [0.484, 0.352, 0.015]
        - type: box
          dimensions: [0.015, 0.352, 0.225]
        - type: box
          dimensions: [0.015, 0.352, 0.225]
        - type: box
          dimensions: [0.454, 0.015, 0.225]
        - type: box
          dimensions: [0.454, 0.015, 0.225]
      primitive_poses:
        - position: {x: 0.494, y: 0.307, z: -0.022}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.259, y: 0.307, z: 0.098}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.728, y: 0.307, z: 0.098}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.494, y: 0.139, z: 0.098}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.494, y: 0.476, z: 0.098}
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
          dimensions: [0.083, 0.04, 0.061]
      primitive_poses:
        - position: {x: 0.44, y: 0.383, z: 0.017}
          orientation: {x: 0.0, y: 0.0, z: -0.0878864653028853, w: 0.9961304980857502}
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
          dimensions: [0.041, 0.069, 0.053]
      primitive_poses:
        - position: {x: 0.4, y: 0.273, z: 0.012}
          orientation: {x: 0.0, y: 0.0, z: -0.12169758381254774, w: 0.9925672259822949}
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
          dimensions: [0.059, 0.073, 0.034]
      primitive_poses:
        - position: {x: 0.398, y: 0.415, z: 0.003}
          orientation: {x: 0.0, y: 0.0, z: 0.5197001977394362, w: 0.8543487019183624}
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
          dimensions: [0.07, 0.052, 0.032]
      primitive_poses:
        - position: {x: 0.642, y: 0.337, z: 0.002}
          orientation: {x: 0.0, y: 0.0, z: -0.34383700856284716, w: 0.9390293454107558}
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
          dimensions: [0.057, 0.049, 0.048]
      primitive_poses:
        - position: {x: 0.394, y: 0.315, z: 0.01}
          orientation: {x: 0.0, y: 0.0, z: 0.46000426332054073, w: 0.8879167065254076}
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
          dimensions: [0.06, 0.06, 0.707]
      primitive_poses:
        - position: {x: 0.456, y: -0.479, z: 0.122}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.456, y: -0.479, z: -0.246}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
