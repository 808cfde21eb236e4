name: panda_cage_0007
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
          dimensions: [0.1, 0.1, 0.143]
      primitive_poses:
        - position: {x: 0.574, y: 0.135, z: 0.071}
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
          dimensions: [0.381, 0.455, 0.02]
        - type: box
          dimensions: [0.381, 0.455, 0.02]
        - type: box
          dimensions: [0.02, 0.455, 0.367]
        - type: box
          dimensions: [0.361, 0.02, 0.367]
        - type: box
          dimensions: [0.361, 0.02, 0.367]
        - type: box
          dimensions: [0.02, 0.059, 0.367]
        - type: box
          dimensions: [0.02, 0.053, 0.367]
        - type: box
          dimensions: [0.02, 0.304, 0.124]
        - type: box
          dimensions: [0.02, 0.304, 0.023]
      primitive_poses:
        - position: {x: 0.574, y: 0.135, z: 0.153}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.574, y: 0.135, z: 0.54}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.755, y: 0.135, z: 0.346}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.564, y: -0.083, z: 0.346}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.564, y: 0.353, z: 0.346}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.394, y: -0.044, z: 0.346}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.394, y: 0.316, z: 0.346}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.394, y: 0.138, z: 0.225}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 0.394, y: 0.138, z: 0.519}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
