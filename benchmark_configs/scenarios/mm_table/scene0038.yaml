name: mm_table_0038
fixed_frame_transforms:
  []
robot_state:
  joint_state:
    name: []
    position: []
world:
  collision_objects:
    - id: table
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [1.592, 0.995, 0.04]
        - type: box
          dimensions: [0.05, 0.05, 0.756]
        - type: box
          dimensions: [0.05, 0.05, 0.756]
        - type: box
          dimensions: [0.05, 0.05, 0.756]
        - type: box
          dimensions: [0.05, 0.05, 0.756]
      primitive_poses:
        - position: {x: 0.079, y: -0.21, z: 0.776}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.667, y: -0.657, z: 0.378}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.824, y: -0.657, z: 0.378}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.667, y: 0.238, z: 0.378}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.824, y: 0.238, z: 0.378}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: clutter_0
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: cylinder
          dimensions: [0.165, 0.043]
      primitive_poses:
        - position: {x: -0.308, y: -0.352, z: 0.879}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: clutter_1
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.071, 0.101, 0.181]
      primitive_poses:
        - position: {x: -0.37, y: -0.294, z: 0.887}
          orientation: {x: 0.0, y: 0.0, z: -0.6907313803714157, w: 0.7231114438108407}
      meshes:
        []
      mesh_poses:
        []
    - id: clutter_2
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.058, 0.094, 0.125]
      primitive_poses:
        - position: {x: -0.243, y: -0.142, z: 0.859}
          orientation: {x: 0.0, y: 0.0, z: 0.5546980299408292, w: 0.8320517385233703}
      meshes:
        []
      mesh_poses:
        []
    - id: clutter_3
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.098, 0.076, 0.082]
      primitive_poses:
        - position: {x: 0.116, y: -0.202, z: 0.837}
          orientation: {x: 0.0, y: 0.0, z: 0.36627252908604757, w: 0.9305076219123143}
      meshes:
        []
      mesh_poses:
        []
    - id: clutter_4
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: cylinder
          dimensions: [0.203, 0.025]
      primitive_poses:
        - position: {x: -0.116, y: -0.115, z: 0.898}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: clutter_5
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.102, 0.085, 0.189]
      primitive_poses:
        - position: {x: -0.461, y: -0.373, z: 0.891}
          orientation: {x: 0.0, y: 0.0, z: -0.5438347906836426, w: 0.8391923024206541}
      meshes:
        []
      mesh_poses:
        []
    - id: clutter_6
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: cylinder
          dimensions: [0.117, 0.026]
      primitive_poses:
        - position: {x: 0.327, y: 0.166, z: 0.855}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: clutter_7
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: cylinder
          dimensions: [0.186, 0.049]
      primitive_poses:
        - position: {x: -0.477, y: -0.222, z: 0.889}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
