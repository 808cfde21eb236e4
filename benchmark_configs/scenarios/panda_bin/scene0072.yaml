name: panda_bin_0072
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
          dimensions: [0.561, 0.532, 0.05]
      primitive_poses:
        - position: {x: 0.536, y: -0.131, z: -0.131}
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
          dimensions: [0.491, 0.462, 0.015]
        - type: box
          dimensions: [0.015, 0.462, 0.185]
        - type: box
          dimensions: [0.015, 0.462, 0.185]
        - type: box
          dimensions: [0.461, 0.015, 0.185]
        - type: box
          dimensions: [0.461, 0.015, 0.185]
      primitive_poses:
        - position: {x: 0.536, y: -0.131, z: -0.098}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.298, y: -0.131, z: 0.002}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.775, y: -0.131, z: 0.002}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.536, y: -0.354, z: 0.002}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.536, y: 0.093, z: 0.002}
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
          dimensions: [0.082, 0.082, 0.036]
      primitive_poses:
        - position: {x: 0.487, y: -0.151, z: -0.073}
          orientation: {x: 0.0, y: 0.0, z: -0.1893498734662394, w: 0.9819096829231898}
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
          dimensions: [0.08, 0.082, 0.033]
      primitive_poses:
        - position: {x: 0.559, y: -0.152, z: -0.074}
          orientation: {x: 0.0, y: 0.0, z: -0.5046702815114839, w: 0.863312172368211}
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
          dimensions: [0.061, 0.055, 0.039]
      primitive_poses:
        - position: {x: 0.375, y: -0.255, z: -0.071}
          orientation: {x: 0.0, y: 0.0, z: -0.3518062408484706, w: 0.9360728438001329}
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
          dimensions: [0.043, 0.048, 0.063]
      primitive_poses:
        - position: {x: 0.663, y: -0.289, z: -0.059}
          orientation: {x: 0.0, y: 0.0, z: 0.4894858139541576, w: 0.8720112602126396}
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
          dimensions: [0.042, 0.07, 0.068]
      primitive_poses:
        - position: {x: 0.611, y: -0.106, z: -0.056}
          orientation: {x: 0.0, y: 0.0, z: -0.525667857209864, w: 0.8506898987859148}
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
          dimensions: [0.06, 0.06, 0.715]
      primitive_poses:
        - position: {x: 0.461, y: 0.415, z: 0.13}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.461, y: 0.415, z: -0.242}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
