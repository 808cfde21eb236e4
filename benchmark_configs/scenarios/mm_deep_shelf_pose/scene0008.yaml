name: mm_deep_shelf_0008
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
          dimensions: [0.726, 1.789, 0.03]
        - type: box
          dimensions: [0.726, 1.789, 0.03]
        - type: box
          dimensions: [0.726, 1.789, 0.03]
        - type: box
          dimensions: [0.726, 1.789, 0.03]
        - type: box
          dimensions: [0.726, 0.03, 1.841]
        - type: box
          dimensions: [0.726, 0.03, 1.841]
        - type: box
          dimensions: [0.03, 1.849, 1.841]
        - type: box
          dimensions: [0.726, 0.03, 1.342]
      primitive_poses:
        - position: {x: 2.62, y: -0.564, z: 0.454}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.62, y: -0.564, z: 0.911}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.62, y: -0.564, z: 1.369}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.62, y: -0.564, z: 1.826}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.62, y: -1.474, z: 0.921}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.62, y: 0.345, z: 0.921}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.998, y: -0.564, z: 0.921}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.62, y: -0.564, z: 1.14}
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
          dimensions: [0.096, 0.185, 0.164]
      primitive_poses:
        - position: {x: 2.884, y: -1.201, z: 0.551}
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
          dimensions: [0.134, 0.198, 0.123]
      primitive_poses:
        - position: {x: 2.899, y: -0.929, z: 0.988}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
    - id: shelf_item_2
      header: {frame_id: odom}
      pose:
        position: {x: 0.0, y: 0.0, z: 0.0}
        orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      primitives:
        - type: box
          dimensions: [0.181, 0.143, 0.25]
      primitive_poses:
        - position: {x: 2.853, y: -1.32, z: 1.509}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
