name: panda_bin_0100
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
          dimensions: [0.491, 0.435, 0.05]
      primitive_poses:
        - position: {x: 0.503, y: 0.245, z: -0.228}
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
          dimensions: [0.421, 0.365, 0.015]
        - type: box
          dimensions: [0.015, 0.365, 0.202]
        - type: box
          dimensions: [0.015, 0.365, 0.202]
        - type: box
          dimensions: [0.391, 0.015, 0.202]
        - type: box
          dimensions: [0.391, 0.015, 0.202]
      primitive_poses:
        - position: {x: 0.503, y: 0.245, z: -0.196}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.3, y: 0.245, z: -0.087}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.706, y: 0.245, z: -0.087}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.503, y: 0.07, z: -0.087}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.503, y: 0.42, z: -0.087}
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
          dimensions: [0.088, 0.058, 0.065]
      primitive_poses:
        - position: {x: 0.389, y: 0.189, z: -0.156}
          orientation: {x: 0.0, y: 0.0, z: 0.5265182841329615, w: 0.8501638056714024}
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
          dimensions: [0.042, 0.045, 0.039]
      primitive_poses:
        - position: {x: 0.586, y: 0.36, z: -0.169}
          orientation: {x: 0.0, y: 0.0, z: 0.45199449079634385, w: 0.89202072862112}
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
          dimensions: [0.081, 0.071, 0.065]
      primitive_poses:
        - position: {x: 0.612, y: 0.317, z: -0.156}
          orientation: {x: 0.0, y: 0.0, z: 0.5243912314639697, w: 0.8514774432500848}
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
          dimensions: [0.078, 0.089, 0.037]
      primitive_poses:
        - position: {x: 0.547, y: 0.323, z: -0.17}
          orientation: {x: 0.0, y: 0.0, z: -0.5838801704830624, w: 0.811839852752173}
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
          dimensions: [0.077, 0.045, 0.067]
      primitive_poses:
        - position: {x: 0.482, y: 0.229, z: -0.154}
          orientation: {x: 0.0, y: 0.0, z: 0.4648808230383335, w: 0.885373266126328}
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
          dimensions: [0.06, 0.06, 0.614]
      primitive_poses:
        - position: {x: 0.345, y: -0.345, z: 0.029}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.345, y: -0.345, z: -0.293}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
