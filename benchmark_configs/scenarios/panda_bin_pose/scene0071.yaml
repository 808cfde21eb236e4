name: panda_bin_0071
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
          dimensions: [0.484, 0.549, 0.05]
      primitive_poses:
        - position: {x: 0.566, y: 0.328, z: -0.227}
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
          dimensions: [0.414, 0.479, 0.015]
        - type: box
          dimensions: [0.015, 0.479, 0.288]
        - type: box
          dimensions: [0.015, 0.479, 0.288]
        - type: box
          dimensions: [0.384, 0.015, 0.288]
        - type: box
          dimensions: [0.384, 0.015, 0.288]
      primitive_poses:
        - position: {x: 0.566, y: 0.328, z: -0.195}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.366, y: 0.328, z: -0.044}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.766, y: 0.328, z: -0.044}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.566, y: 0.096, z: -0.044}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.566, y: 0.56, z: -0.044}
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
          dimensions: [0.057, 0.078, 0.063]
      primitive_poses:
        - position: {x: 0.627, y: 0.276, z: -0.156}
          orientation: {x: 0.0, y: 0.0, z: 0.09784320997617732, w: 0.995201841970541}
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
          dimensions: [0.049, 0.047, 0.041]
      primitive_poses:
        - position: {x: 0.673, y: 0.37, z: -0.167}
          orientation: {x: 0.0, y: 0.0, z: -0.583068038825556, w: 0.8124233269054502}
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
          dimensions: [0.07, 0.067, 0.065]
      primitive_poses:
        - position: {x: 0.481, y: 0.283, z: -0.155}
          orientation: {x: 0.0, y: 0.0, z: 0.17706152929301175, w: 0.9841997840095373}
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
          dimensions: [0.052, 0.08, 0.037]
      primitive_poses:
        - position: {x: 0.57, y: 0.397, z: -0.169}
          orientation: {x: 0.0, y: 0.0, z: 0.5068269826003879, w: 0.8620478001295439}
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
          dimensions: [0.087, 0.058, 0.036]
      primitive_poses:
        - position: {x: 0.506, y: 0.487, z: -0.169}
          orientation: {x: 0.0, y: 0.0, z: 0.06395631828030929, w: 0.99795269895523}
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
          dimensions: [0.06, 0.06, 0.634]
      primitive_poses:
        - position: {x: 0.468, y: -0.407, z: 0.049}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.468, y: -0.407, z: -0.283}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
