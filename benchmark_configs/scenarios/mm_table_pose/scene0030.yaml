name: mm_table_0030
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
          dimensions: [1.346, 0.711, 0.04]
        - type: box
          dimensions: [0.05, 0.05, 0.752]
        - type: box
          dimensions: [0.05, 0.05, 0.752]
        - type: box
          dimensions: [0.05, 0.05, 0.752]
        - type: box
          dimensions: [0.05, 0.05, 0.752]
      primitive_poses:
        - position: {x: 0.033, y: 0.159, z: 0.772}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.59, y: -0.147, z: 0.376}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.657, y: -0.147, z: 0.376}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.59, y: 0.464, z: 0.376}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.657, y: 0.464, z: 0.376}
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
        - type: box
          dimensions: [0.061, 0.089, 0.114]
      primitive_poses:
        - position: {x: -0.553, y: -0.073, z: 0.849}
          orientation: {x: 0.0, y: 0.0, z: -0.5455120865003422, w: 0.8381029551803544}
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
        - type: cylinder
          dimensions: [0.139, 0.031]
      primitive_poses:
        - position: {x: -0.11, y: 0.303, z: 0.862}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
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
          dimensions: [0.07, 0.061, 0.107]
      primitive_poses:
        - position: {x: 0.533, y: 0.235, z: 0.846}
          orientation: {x: 0.0, y: 0.0, z: 0.10977830083717481, w: 0.9939560979566968}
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
        - type: cylinder
          dimensions: [0.241, 0.04]
      primitive_poses:
        - position: {x: 0.374, y: -0.076, z: 0.913}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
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
        - type: box
          dimensions: [0.075, 0.107, 0.13]
      primitive_poses:
        - position: {x: 0.02, y: -0.049, z: 0.857}
          orientation: {x: 0.0, y: 0.0, z: 0.3002931752092615, w: 0.9538469525677271}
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
        - type: cylinder
          dimensions: [0.141, 0.039]
      primitive_poses:
        - position: {x: -0.272, y: -0.021, z: 0.863}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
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
        - type: box
          dimensions: [0.119, 0.088, 0.069]
      primitive_poses:
        - position: {x: -0.41, y: 0.378, z: 0.827}
          orientation: {x: 0.0, y: 0.0, z: 0.21725361667938584, w: 0.9761151909686308}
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
        - type: box
          dimensions: [0.085, 0.106, 0.094]
      primitive_poses:
        - position: {x: 0.203, y: 0.219, z: 0.839}
          orientation: {x: 0.0, y: 0.0, z: 0.13805763422093945, w: 0.9904241968133237}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
