name: panda_bin_0020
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
          dimensions: [0.51, 0.422, 0.05]
      primitive_poses:
        - position: {x: 0.459, y: -0.322, z: -0.09}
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
          dimensions: [0.44, 0.352, 0.015]
        - type: box
          dimensions: [0.015, 0.352, 0.253]
        - type: box
          dimensions: [0.015, 0.352, 0.253]
        - type: box
          dimensions: [0.41, 0.015, 0.253]
        - type: box
          dimensions: [0.41, 0.015, 0.253]
      primitive_poses:
        - position: {x: 0.459, y: -0.322, z: -0.058}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.247, y: -0.322, z: 0.077}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.671, y: -0.322, z: 0.077}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.459, y: -0.491, z: 0.077}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.459, y: -0.153, z: 0.077}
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
          dimensions: [0.055, 0.081, 0.035]
      primitive_poses:
        - position: {x: 0.54, y: -0.329, z: -0.032}
          orientation: {x: 0.0, y: 0.0, z: -0.13062563953108344, w: 0.9914317638128685}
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
          dimensions: [0.085, 0.072, 0.032]
      primitive_poses:
        - position: {x: 0.356, y: -0.39, z: -0.034}
          orientation: {x: 0.0, y: 0.0, z: 0.6650046169718695, w: 0.746839246026946}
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
          dimensions: [0.048, 0.063, 0.043]
      primitive_poses:
        - position: {x: 0.423, y: -0.432, z: -0.028}
          orientation: {x: 0.0, y: 0.0, z: 0.6003990382810872, w: 0.7997005657314152}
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
          dimensions: [0.078, 0.06, 0.061]
      primitive_poses:
        - position: {x: 0.508, y: -0.328, z: -0.019}
          orientation: {x: 0.0, y: 0.0, z: -0.3824994972760097, w: 0.9239556994702721}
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
          dimensions: [0.048, 0.075, 0.048]
      primitive_poses:
        - position: {x: 0.402, y: -0.279, z: -0.026}
          orientation: {x: 0.0, y: 0.0, z: -0.25030957884256927, w: 0.9681658508435709}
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
          dimensions: [0.06, 0.06, 0.584]
      primitive_poses:
        - position: {x: 0.402, y: 0.398, z: -0.001}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.402, y: 0.398, z: -0.308}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
