# A bookshelf in front of the Panda on a table, for the validity-check micro-benchmark (bench_validity).
# Three boards, two sides and a back; the table top sits just below the robot's base.
name: panda_shelf
world:
  collision_objects:
    - id: table
      header: {frame_id: panda_link0}
      primitives:
        - {type: box, dimensions: [1.6, 1.6, 0.04]}
      primitive_poses:
        - {position: {x: 0.3, y: 0.0, z: -0.021}, orientation: {x: 0, y: 0, z: 0, w: 1}}
    - id: shelf
      header: {frame_id: panda_link0}
      pose: {position: {x: 0.75, y: 0.0, z: 0.0}, orientation: {x: 0, y: 0, z: 0, w: 1}}
      primitives:
        - {type: box, dimensions: [0.35, 0.9, 0.02]}
        - {type: box, dimensions: [0.35, 0.9, 0.02]}
        - {type: box, dimensions: [0.35, 0.9, 0.02]}
        - {type: box, dimensions: [0.35, 0.02, 1.0]}
        - {type: box, dimensions: [0.35, 0.02, 1.0]}
        - {type: box, dimensions: [0.02, 0.9, 1.0]}
      primitive_poses:
        - {position: {x: 0.0, y: 0.0, z: 0.2}, orientation: {x: 0, y: 0, z: 0, w: 1}}
        - {position: {x: 0.0, y: 0.0, z: 0.55}, orientation: {x: 0, y: 0, z: 0, w: 1}}
        - {position: {x: 0.0, y: 0.0, z: 0.99}, orientation: {x: 0, y: 0, z: 0, w: 1}}
        - {position: {x: 0.0, y: 0.45, z: 0.5}, orientation: {x: 0, y: 0, z: 0, w: 1}}
        - {position: {x: 0.0, y: -0.45, z: 0.5}, orientation: {x: 0, y: 0, z: 0, w: 1}}
        - {position: {x: 0.165, y: 0.0, z: 0.5}, orientation: {x: 0, y: 0, z: 0, w: 1}}
