name: panda_cage_0043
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
          dimensions: [0.1, 0.1, 0.14]
      primitive_poses:
        - position: {x: 0.605, y: -0.242, z: 0.07}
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
          dimensions: [0.356, 0.465, 0.02]
        - type: box
          dimensions: [0.356, 0.465, 0.02]
        - type: box
          dimensions: [0.02, 0.465, 0.307]
        - type: box
          dimensions: [0.336, 0.02, 0.307]
        - type: box
          dimensions: [0.336, 0.02, 0.307]
        - type: box
          dimensions: [0.02, 0.036, 0.307]
        - type: box
          dimensions: [0.02, 0.057, 0.307]
        - type: box
          dimensions: [0.02, 0.332, 0.025]
        - type: box
          dimensions: [0.02, 0.332, 0.023]
      primitive_poses:
        - position: {x: 0.605, y: -0.242, z: 0.15}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.605, y: -0.242, z: 0.477}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.773, y: -0.242, z: 0.314}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.595, y: -0.464, z: 0.314}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.595, y: -0.019, z: 0.314}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.437, y: -0.436, z: 0.314}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.437, y: -0.058, z: 0.314}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.437, y: -0.252, z: 0.173}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.437, y: -0.252, z: 0.455}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
