name: panda_bin_0027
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
          dimensions: [0.585, 0.487, 0.05]
      primitive_poses:
        - position: {x: 0.527, y: -0.25, z: -0.051}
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
          dimensions: [0.515, 0.417, 0.015]
        - type: box
          dimensions: [0.015, 0.417, 0.202]
        - type: box
          dimensions: [0.015, 0.417, 0.202]
        - type: box
          dimensions: [0.485, 0.015, 0.202]
        - type: box
          dimensions: [0.485, 0.015, 0.202]
      primitive_poses:
        - position: {x: 0.527, y: -0.25, z: -0.019}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.278, y: -0.25, z: 0.09}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.777, y: -0.25, z: 0.09}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.527, y: -0.451, z: 0.09}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.527, y: -0.049, z: 0.09}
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
          dimensions: [0.058, 0.06, 0.057]
      primitive_poses:
        - position: {x: 0.562, y: -0.292, z: 0.017}
          orientation: {x: 0.0, y: 0.0, z: 0.2318703549116868, w: 0.9727466980222181}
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
          dimensions: [0.069, 0.085, 0.058]
      primitive_poses:
        - position: {x: 0.456, y: -0.262, z: 0.018}
          orientation: {x: 0.0, y: 0.0, z: 0.19670880160760476, w: 0.9804619561054371}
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
          dimensions: [0.06, 0.06, 0.663]
      primitive_poses:
        - position: {x: 0.4, y: 0.417, z: 0.078}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.4, y: 0.417, z: -0.269}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
