name: mm_deep_shelf_0096
fixed_frame_transforms:
  []
robot_state:
  joint_state:
    name: []
    position: []
world:
  collision_objects:
    - id: shelf
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.682, 1.312, 0.03]
        - type: box
          dimensions: [0.682, 1.312, 0.03]
        - type: box
          dimensions: [0.682, 1.312, 0.03]
        - type: box
          dimensions: [0.682, 1.312, 0.03]
        - type: box
          dimensions: [0.682, 0.03, 1.789]
        - type: box
          dimensions: [0.682, 0.03, 1.789]
        - type: box
          dimensions: [0.03, 1.372, 1.789]
      primitive_poses:
        - position: {x: 2.462, y: 0.184, z: 0.433}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.462, y: 0.184, z: 0.88}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.462, y: 0.184, z: 1.327}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.462, y: 0.184, z: 1.774}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.462, y: -0.487, z: 0.895}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.462, y: 0.855, z: 0.895}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.818, y: 0.184, z: 0.895}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: shelf_item_0
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.086, 0.173, 0.121]
      primitive_poses:
        - position: {x: 2.736, y: 0.1, z: 0.955}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: shelf_item_1
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.178, 0.184, 0.125]
      primitive_poses:
        - position: {x: 2.689, y: 0.61, z: 1.405}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
