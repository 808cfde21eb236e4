name: panda_bin_0045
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
          dimensions: [0.589, 0.505, 0.05]
      primitive_poses:
        - position: {x: 0.501, y: 0.153, z: -0.147}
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
          dimensions: [0.519, 0.435, 0.015]
        - type: box
          dimensions: [0.015, 0.435, 0.267]
        - type: box
          dimensions: [0.015, 0.435, 0.267]
        - type: box
          dimensions: [0.489, 0.015, 0.267]
        - type: box
          dimensions: [0.489, 0.015, 0.267]
      primitive_poses:
        - position: {x: 0.501, y: 0.153, z: -0.114}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.249, y: 0.153, z: 0.027}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.753, y: 0.153, z: 0.027}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.501, y: -0.057, z: 0.027}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.501, y: 0.363, z: 0.027}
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
          dimensions: [0.06, 0.086, 0.058]
      primitive_poses:
        - position: {x: 0.414, y: 0.305, z: -0.077}
          orientation: {x: 0.0, y: 0.0, z: 0.14894372827546443, w: 0.9888456734027836}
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
          dimensions: [0.067, 0.054, 0.066]
      primitive_poses:
        - position: {x: 0.483, y: 0.237, z: -0.074}
          orientation: {x: 0.0, y: 0.0, z: 0.1893498734662394, w: 0.9819096829231898}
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
          dimensions: [0.053, 0.085, 0.041]
      primitive_poses:
        - position: {x: 0.506, y: 0.031, z: -0.086}
          orientation: {x: 0.0, y: 0.0, z: 0.5903561359624938, w: 0.807142882475856}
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
          dimensions: [0.076, 0.077, 0.066]
      primitive_poses:
        - position: {x: 0.357, y: 0.265, z: -0.074}
          orientation: {x: 0.0, y: 0.0, z: -0.3875754427123008, w: 0.9218379880469041}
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
          dimensions: [0.046, 0.081, 0.051]
      primitive_poses:
        - position: {x: 0.679, y: 0.027, z: -0.081}
          orientation: {x: 0.0, y: 0.0, z: -0.6213778202299237, w: 0.783511074922562}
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
          dimensions: [0.06, 0.06, 0.691]
      primitive_poses:
        - position: {x: 0.479, y: -0.391, z: 0.106}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.479, y: -0.391, z: -0.254}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
