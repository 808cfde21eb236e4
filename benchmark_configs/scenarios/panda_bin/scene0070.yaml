name: panda_bin_0070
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
          dimensions: [0.539, 0.403, 0.05]
      primitive_poses:
        - position: {x: 0.518, y: -0.118, z: -0.085}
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
          dimensions: [0.469, 0.333, 0.015]
        - type: box
          dimensions: [0.015, 0.333, 0.276]
        - type: box
          dimensions: [0.015, 0.333, 0.276]
        - type: box
          dimensions: [0.439, 0.015, 0.276]
        - type: box
          dimensions: [0.439, 0.015, 0.276]
      primitive_poses:
        - position: {x: 0.518, y: -0.118, z: -0.053}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.292, y: -0.118, z: 0.093}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.745, y: -0.118, z: 0.093}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.518, y: -0.277, z: 0.093}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.518, y: 0.041, z: 0.093}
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
          dimensions: [0.072, 0.081, 0.063]
      primitive_poses:
        - position: {x: 0.623, y: -0.187, z: -0.014}
          orientation: {x: 0.0, y: 0.0, z: -0.518418090504517, w: 0.8551272907805307}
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
          dimensions: [0.052, 0.084, 0.058]
      primitive_poses:
        - position: {x: 0.563, y: -0.165, z: -0.016}
          orientation: {x: 0.0, y: 0.0, z: -0.15783718701154897, w: 0.9874651499654463}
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
          dimensions: [0.058, 0.078, 0.058]
      primitive_poses:
        - position: {x: 0.41, y: -0.197, z: -0.016}
          orientation: {x: 0.0, y: 0.0, z: 0.5404736797528128, w: 0.841360922253021}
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
          dimensions: [0.048, 0.078, 0.052]
      primitive_poses:
        - position: {x: 0.523, y: -0.136, z: -0.019}
          orientation: {x: 0.0, y: 0.0, z: -0.2343014945290669, w: 0.9721639829069197}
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
          dimensions: [0.06, 0.06, 0.637]
      primitive_poses:
        - position: {x: 0.447, y: 0.308, z: 0.052}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.447, y: 0.308, z: -0.282}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
