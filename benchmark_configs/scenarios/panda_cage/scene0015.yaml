name: panda_cage_0015
fixed_frame_transforms:
  []
robot_state:
  joint_state:
    name: []
    position: []
world:
  collision_objects:
    - id: robot_table
      header: {frame_id: panda_link0}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [1.4, 1.4, 0.04]
      primitive_poses:
        - position: {x: 0.3, y: 0.0, z: -0.021}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: cage_stand
      header: {frame_id: panda_link0}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.1, 0.1, 0.288]
      primitive_poses:
        - position: {x: 0.521, y: 0.233, z: 0.144}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: cage
      header: {frame_id: panda_link0}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.408, 0.443, 0.02]
        - type: box
          dimensions: [0.408, 0.443, 0.02]
        - type: box
          dimensions: [0.02, 0.443, 0.279]
        - type: box
          dimensions: [0.388, 0.02, 0.279]
        - type: box
          dimensions: [0.388, 0.02, 0.279]
        - type: box
          dimensions: [0.02, 0.145, 0.279]
        - type: box
          dimensions: [0.02, 0.022, 0.279]
        - type: box
          dimensions: [0.02, 0.235, 0.033]
        - type: box
          dimensions: [0.02, 0.235, 0.028]
      primitive_poses:
        - position: {x: 0.521, y: 0.233, z: 0.298}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.521, y: 0.233, z: 0.597}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.715, y: 0.233, z: 0.448}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.511, y: 0.021, z: 0.448}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.511, y: 0.444, z: 0.448}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.327, y: 0.104, z: 0.448}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.327, y: 0.423, z: 0.448}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.327, y: 0.295, z: 0.325}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.327, y: 0.295, z: 0.573}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
