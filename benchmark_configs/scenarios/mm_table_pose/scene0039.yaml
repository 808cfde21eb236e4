name: mm_table_0039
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
          dimensions: [1.278, 0.828, 0.04]
        - type: box
          dimensions: [0.05, 0.05, 0.677]
        - type: box
          dimensions: [0.05, 0.05, 0.677]
        - type: box
          dimensions: [0.05, 0.05, 0.677]
        - type: box
          dimensions: [0.05, 0.05, 0.677]
      primitive_poses:
        - position: {x: 0.054, y: 0.176, z: 0.697}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.535, y: -0.188, z: 0.338}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.643, y: -0.188, z: 0.338}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.535, y: 0.54, z: 0.338}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.643, y: 0.54, z: 0.338}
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
          dimensions: [0.119, 0.096, 0.149]
      primitive_poses:
        - position: {x: -0.219, y: 0.37, z: 0.791}
          orientation: {x: 0.0, y: 0.0, z: 0.6438351856327738, w: 0.7651642005094147}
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
          dimensions: [0.106, 0.068, 0.119]
      primitive_poses:
        - position: {x: -0.439, y: 0.451, z: 0.776}
          orientation: {x: 0.0, y: 0.0, z: 0.5991988124335301, w: 0.8006002642881448}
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
          dimensions: [0.098, 0.059, 0.11]
      primitive_poses:
        - position: {x: -0.369, y: 0.419, z: 0.771}
          orientation: {x: 0.0, y: 0.0, z: 0.5617503462089396, w: 0.8273068043562415}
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
          dimensions: [0.191, 0.038]
      primitive_poses:
        - position: {x: 0.009, y: 0.399, z: 0.813}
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
          dimensions: [0.1, 0.107, 0.195]
      primitive_poses:
        - position: {x: 0.077, y: 0.44, z: 0.814}
          orientation: {x: 0.0, y: 0.0, z: 0.39401876037078043, w: 0.9191023971657747}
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
          dimensions: [0.112, 0.056, 0.195]
      primitive_poses:
        - position: {x: -0.229, y: 0.063, z: 0.814}
          orientation: {x: 0.0, y: 0.0, z: -0.6495557555564224, w: 0.7603139617444397}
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
          dimensions: [0.072, 0.036]
      primitive_poses:
        - position: {x: 0.205, y: 0.091, z: 0.753}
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
        - type: box
          dimensions: [0.058, 0.094, 0.104]
      primitive_poses:
        - position: {x: -0.036, y: 0.315, z: 0.769}
          orientation: {x: 0.0, y: 0.0, z: 0.677604181773364, w: 0.7354267963864588}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
