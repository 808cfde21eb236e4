name: panda_bin_0079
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
          dimensions: [0.567, 0.511, 0.05]
      primitive_poses:
        - position: {x: 0.471, y: -0.24, z: -0.084}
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
          dimensions: [0.497, 0.441, 0.015]
        - type: box
          dimensions: [0.015, 0.441, 0.206]
        - type: box
          dimensions: [0.015, 0.441, 0.206]
        - type: box
          dimensions: [0.467, 0.015, 0.206]
        - type: box
          dimensions: [0.467, 0.015, 0.206]
      primitive_poses:
        - position: {x: 0.471, y: -0.24, z: -0.051}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.229, y: -0.24, z: 0.059}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.712, y: -0.24, z: 0.059}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.471, y: -0.453, z: 0.059}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.471, y: -0.027, z: 0.059}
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
          dimensions: [0.061, 0.063, 0.063]
      primitive_poses:
        - position: {x: 0.297, y: -0.135, z: -0.012}
          orientation: {x: 0.0, y: 0.0, z: -0.19915933922989795, w: 0.9799671206716634}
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
          dimensions: [0.044, 0.085, 0.051]
      primitive_poses:
        - position: {x: 0.445, y: -0.288, z: -0.018}
          orientation: {x: 0.0, y: 0.0, z: -0.20405666493074615, w: 0.9789590785611731}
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
          dimensions: [0.045, 0.089, 0.047]
      primitive_poses:
        - position: {x: 0.327, y: -0.262, z: -0.02}
          orientation: {x: 0.0, y: 0.0, z: 0.6154840660891978, w: 0.7881493287380938}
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
          dimensions: [0.066, 0.045, 0.055]
      primitive_poses:
        - position: {x: 0.54, y: -0.145, z: -0.016}
          orientation: {x: 0.0, y: 0.0, z: -0.180505137003362, w: 0.9835740417047399}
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
          dimensions: [0.052, 0.074, 0.043]
      primitive_poses:
        - position: {x: 0.323, y: -0.115, z: -0.022}
          orientation: {x: 0.0, y: 0.0, z: 0.2575637147260209, w: 0.9662613170651783}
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
          dimensions: [0.06, 0.06, 0.622]
      primitive_poses:
        - position: {x: 0.305, y: 0.451, z: 0.037}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.305, y: 0.451, z: -0.289}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
