name: mm_deep_shelf_0091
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
          dimensions: [0.702, 1.516, 0.03]
        - type: box
          dimensions: [0.702, 1.516, 0.03]
        - type: box
          dimensions: [0.702, 1.516, 0.03]
        - type: box
          dimensions: [0.702, 1.516, 0.03]
        - type: box
          dimensions: [0.702, 0.03, 1.798]
        - type: box
          dimensions: [0.702, 0.03, 1.798]
        - type: box
          dimensions: [0.03, 1.576, 1.798]
      primitive_poses:
        - position: {x: 2.692, y: -0.48, z: 0.461}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.692, y: -0.48, z: 0.902}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.692, y: -0.48, z: 1.342}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.692, y: -0.48, z: 1.783}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.692, y: -1.253, z: 0.899}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.692, y: 0.293, z: 0.899}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 3.058, y: -0.48, z: 0.899}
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
          dimensions: [0.17, 0.168, 0.13]
      primitive_poses:
        - position: {x: 2.954, y: -0.195, z: 1.422}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
