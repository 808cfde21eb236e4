name: panda_bin_0046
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
          dimensions: [0.466, 0.426, 0.05]
      primitive_poses:
        - position: {x: 0.539, y: -0.229, z: -0.237}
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
          dimensions: [0.396, 0.356, 0.015]
        - type: box
          dimensions: [0.015, 0.356, 0.23]
        - type: box
          dimensions: [0.015, 0.356, 0.23]
        - type: box
          dimensions: [0.366, 0.015, 0.23]
        - type: box
          dimensions: [0.366, 0.015, 0.23]
      primitive_poses:
        - position: {x: 0.539, y: -0.229, z: -0.205}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.349, y: -0.229, z: -0.082}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.73, y: -0.229, z: -0.082}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.539, y: -0.4, z: -0.082}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.539, y: -0.058, z: -0.082}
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
          dimensions: [0.087, 0.068, 0.031]
      primitive_poses:
        - position: {x: 0.671, y: -0.261, z: -0.182}
          orientation: {x: 0.0, y: 0.0, z: -0.16622483788139697, w: 0.9860878780673167}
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
          dimensions: [0.045, 0.053, 0.035]
      primitive_poses:
        - position: {x: 0.412, y: -0.28, z: -0.18}
          orientation: {x: 0.0, y: 0.0, z: -0.5617503462089396, w: 0.8273068043562415}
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
          dimensions: [0.068, 0.084, 0.049]
      primitive_poses:
        - position: {x: 0.412, y: -0.223, z: -0.173}
          orientation: {x: 0.0, y: 0.0, z: -0.0019999986666669333, w: 0.9999980000006666}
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
          dimensions: [0.082, 0.042, 0.04]
      primitive_poses:
        - position: {x: 0.502, y: -0.22, z: -0.177}
          orientation: {x: 0.0, y: 0.0, z: 0.3031533604563804, w: 0.9529417820853506}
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
          dimensions: [0.087, 0.048, 0.062]
      primitive_poses:
        - position: {x: 0.564, y: -0.321, z: -0.166}
          orientation: {x: 0.0, y: 0.0, z: -0.6691021539463423, w: 0.7431704431584757}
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
          dimensions: [0.06, 0.06, 0.625]
      primitive_poses:
        - position: {x: 0.47, y: 0.316, z: 0.04}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.47, y: 0.316, z: -0.288}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
