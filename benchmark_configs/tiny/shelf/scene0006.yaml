name: tiny_shelf
world:
  collision_objects:
    - id: shelf
      header: {frame_id: panda_link0}
      pose: {position: {x: 0.75, y: 0.0, z: 0.0}, orientation: {x: 0, y: 0, z: 0, w: 1}}
      primitives:
        - {type: box, dimensions: [0.32, 0.84, 0.02]}
        - {type: box, dimensions: [0.32, 0.84, 0.02]}
        - {type: box, dimensions: [0.32, 0.84, 0.02]}
        - {type: box, dimensions: [0.32, 0.02, 0.74]}
        - {type: box, dimensions: [0.32, 0.02, 0.74]}
        - {type: box, dimensions: [0.02, 0.84, 0.74]}
      primitive_poses:
        - {position: {x: 0.0, y: 0.0, z: 0.20}, orientation: {x: 0, y: 0, z: 0, w: 1}}
        - {position: {x: 0.0, y: 0.0, z: 0.55}, orientation: {x: 0, y: 0, z: 0, w: 1}}
        - {position: {x: 0.0, y: 0.0, z: 0.90}, orientation: {x: 0, y: 0, z: 0, w: 1}}
        - {position: {x: 0.0, y: 0.41, z: 0.55}, orientation: {x: 0, y: 0, z: 0, w: 1}}
        - {position: {x: 0.0, y: -0.41, z: 0.55}, orientation: {x: 0, y: 0, z: 0, w: 1}}
        - {position: {x: 0.15, y: 0.0, z: 0.55}, orientation: {x: 0, y: 0, z: 0, w: 1}}
    - id: floor
      header: {frame_id: panda_link0}
      primitives:
        - {type: box, dimensions: [2.0, 2.0, 0.02]}
      primitive_poses:
        - {position: {x: 0.0, y: 0.0, z: -0.02}, orientation: {x: 0, y: 0, z: 0, w: 1}}
