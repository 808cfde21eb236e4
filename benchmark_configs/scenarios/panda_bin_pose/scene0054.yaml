name: panda_bin_0054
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
          dimensions: [0.481, 0.449, 0.05]
      primitive_poses:
        - position: {x: 0.51, y: -0.286, z: -0.182}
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
          dimensions: [0.411, 0.379, 0.015]
        - type: box
          dimensions: [0.015, 0.379, 0.221]
        - type: box
          dimensions: [0.015, 0.379, 0.221]
        - type: box
          dimensions: [0.381, 0.015, 0.221]
        - type: box
          dimensions: [0.381, 0.015, 0.221]
      primitive_poses:
        - position: {x: 0.51, y: -0.286, z: -0.15}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.312, y: -0.286, z: -0.032}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.708, y: -0.286, z: -0.032}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.51, y: -0.468, z: -0.032}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.51, y: -0.104, z: -0.032}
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
          dimensions: [0.068, 0.073, 0.062]
      primitive_poses:
        - position: {x: 0.561, y: -0.234, z: -0.112}
          orientation: {x: 0.0, y: 0.0, z: -0.06844644271258672, w: 0.9976547922402782}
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
          dimensions: [0.081, 0.053, 0.04]
      primitive_poses:
        - position: {x: 0.509, y: -0.357, z: -0.122}
          orientation: {x: 0.0, y: 0.0, z: -0.5695842938384343, w: 0.8219329243999003}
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
          dimensions: [0.047, 0.088, 0.047]
      primitive_poses:
        - position: {x: 0.537, y: -0.288, z: -0.119}
          orientation: {x: 0.0, y: 0.0, z: 0.309341034330896, w: 0.9509511682936677}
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
          dimensions: [0.06, 0.047, 0.054]
      primitive_poses:
        - position: {x: 0.599, y: -0.259, z: -0.116}
          orientation: {x: 0.0, y: 0.0, z: 0.2652854808135934, w: 0.9641699091288323}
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
          dimensions: [0.06, 0.06, 0.721]
      primitive_poses:
        - position: {x: 0.411, y: 0.368, z: 0.136}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.411, y: 0.368, z: -0.239}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
