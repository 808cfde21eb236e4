name: mm_deep_shelf_0097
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
          dimensions: [0.796, 1.293, 0.03]
        - type: box
          dimensions: [0.796, 1.293, 0.03]
        - type: box
          dimensions: [0.796, 1.293, 0.03]
        - type: box
          dimensions: [0.796, 0.03, 1.304]
        - type: box
          dimensions: [0.796, 0.03, 1.304]
        - type: box
          dimensions: [0.03, 1.353, 1.304]
        - type: box
          dimensions: [0.796, 0.03, 0.823]
      primitive_poses:
        - position: {x: 2.759, y: 0.701, z: 0.436}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.759, y: 0.701, z: 0.862}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.759, y: 0.701, z: 1.289}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.759, y: 0.039, z: 0.652}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.759, y: 1.363, z: 0.652}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 3.172, y: 0.701, z: 0.652}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: 2.759, y: 0.701, z: 0.862}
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
          dimensions: [0.081, 0.117, 0.162]
      primitive_poses:
        - position: {x: 3.032, y: 0.791, z: 0.531}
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
          dimensions: [0.178, 0.114, 0.161]
      primitive_poses:
        - position: {x: 3.053, y: 0.421, z: 0.958}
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
          dimensions: [0.15, 0.133, 0.145]
      primitive_poses:
        - position: {x: 3.038, y: 0.912, z: 0.95}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
      meshes:
        []
      mesh_poses:
        []
is_diff: false
