name: panda_bin_0088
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
          dimensions: [0.589, 0.418, 0.05]
      primitive_poses:
        - position: {x: 0.498, y: 0.154, z: -0.094}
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
          dimensions: [0.519, 0.348, 0.015]
        - type: box
          dimensions: [0.015, 0.348, 0.205]
        - type: box
          dimensions: [0.015, 0.348, 0.205]
        - type: box
          dimensions: [0.489, 0.015, 0.205]
        - type: box
          dimensions: [0.489, 0.015, 0.205]
      primitive_poses:
        - position: {x: 0.498, y: 0.154, z: -0.062}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.245, y: 0.154, z: 0.048}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.75, y: 0.154, z: 0.048}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.498, y: -0.012, z: 0.048}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.498, y: 0.321, z: 0.048}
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
          dimensions: [0.064, 0.067, 0.059]
      primitive_poses:
        - position: {x: 0.621, y: 0.062, z: -0.025}
          orientation: {x: 0.0, y: 0.0, z: -0.2893043203660923, w: 0.95723717553045}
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
          dimensions: [0.057, 0.046, 0.035]
      primitive_poses:
        - position: {x: 0.45, y: 0.047, z: -0.037}
          orientation: {x: 0.0, y: 0.0, z: -0.3031533604563804, w: 0.9529417820853506}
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
          dimensions: [0.088, 0.086, 0.035]
      primitive_poses:
        - position: {x: 0.478, y: 0.164, z: -0.037}
          orientation: {x: 0.0, y: 0.0, z: 0.15536803346720587, w: 0.9878566566949545}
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
          dimensions: [0.077, 0.064, 0.053]
      primitive_poses:
        - position: {x: 0.552, y: 0.061, z: -0.028}
          orientation: {x: 0.0, y: 0.0, z: -0.2893043203660923, w: 0.95723717553045}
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
          dimensions: [0.068, 0.058, 0.043]
      primitive_poses:
        - position: {x: 0.318, y: 0.105, z: -0.033}
          orientation: {x: 0.0, y: 0.0, z: 0.31314235413562463, w: 0.9497061998567763}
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
          dimensions: [0.06, 0.06, 0.767]
      primitive_poses:
        - position: {x: 0.343, y: -0.373, z: 0.182}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.343, y: -0.373, z: -0.216}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
