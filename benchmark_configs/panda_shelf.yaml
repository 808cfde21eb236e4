# Shelf pick-and-place (paper Fig. 2a): a 2-4 level shelf in front of the Panda, reach into a cell.
# 100 generated queries (benchmark_configs/scenarios/panda_shelf, docs/scenarios.md), joint goals and the pose-goal
# variant; the paper's protocol: every planner, 5 s per run, 5 runs per query.
robot:
  urdf: ../robots/panda/panda_mesh.urdf   # the vendor's meshes (numbers count on meshed robots)
  packages: {panda: ../robots/panda}
  srdf: ../robots/panda/panda.srdf
  group: panda_arm
  end_effector: panda_hand
problems:
  - {name: panda_shelf, folder: scenarios/panda_shelf}
  - {name: panda_shelf_pose, folder: scenarios/panda_shelf_pose}
planners:
  - {name: MGS}
  - {name: WAStar, params: {weight: 50}}  # the paper's w = 50, as MGS's epsilon
  - {name: MHAStar}  # w1 * w2 = 10 * 5 = 50, the same bound
  - {name: RRTConnect}
  - {name: BiTRRT}
  - {name: PRM}
  - {name: RRT}
  - {name: BiEST}
  - {name: RRTstar}
time_limit: 5
runs: 5
# Motions checked in 8-step segments of 8 x the resolution (the same states): BiTRRT only connects trees closer
# than 10 segments, which at 1 degree per segment it almost never does (docs/benchmark.md).
valid_segment_count_factor: 8
# The links the group moves keep 1 cm from the obstacles while planning (the problem sets keep 1.2 cm at
# start and goal); paths are re-checked against the real geometry at 4x finer resolution (docs/benchmark.md).
padding: 0.01
time_parameterization:
  dt: 0.1
  # Franka Emika's published joint acceleration limits (rad/s^2); velocities come from the URDF.
  acceleration_limits: {panda_joint1: 15, panda_joint2: 7.5, panda_joint3: 10, panda_joint4: 12.5,
                        panda_joint5: 15, panda_joint6: 20, panda_joint7: 20}
output: ../build/results/panda_shelf
