name: panda_cage_0042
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
          dimensions: [0.1, 0.1, 0.299]
      primitive_poses:
        - position: {x: 0.528, y: 0.198, z: 0.15}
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
          dimensions: [0.375, 0.359, 0.02]
        - type: box
          dimensions: [0.375, 0.359, 0.02]
        - type: box
          dimensions: [0.02, 0.359, 0.322]
        - type: box
          dimensions: [0.355, 0.02, 0.322]
        - type: box
          dimensions: [0.355, 0.02, 0.322]
        - type: box
          dimensions: [0.02, 0.033, 0.322]
        - type: box
          dimensions: [0.02, 0.053, 0.322]
        - type: box
          dimensions: [0.02, 0.233, 0.079]
        - type: box
          dimensions: [0.02, 0.233, 0.03]
      primitive_poses:
        - position: {x: 0.528, y: 0.198, z: 0.309}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.528, y: 0.198, z: 0.651}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.705, y: 0.198, z: 0.48}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.518, y: 0.029, z: 0.48}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.518, y: 0.368, z: 0.48}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.35, y: 0.055, z: 0.48}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.35, y: 0.332, z: 0.48}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.35, y: 0.188, z: 0.358}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.35, y: 0.188, z: 0.626}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
