# The paper's mobile-manipulation benchmark (Section V-A): the four Ridgeback + UR10e scenarios, joint goals,
# 100 queries each, every planner at 5 s, 5 runs. With full.yaml (the three Panda scenarios; a configuration
# holds one robot) it makes the seven-scenario benchmark that scripts/full_benchmark.sh runs and merges into one
# database. The pose-goal variants are in mm_*.yaml.
robot:
  urdf: ../robots/ridgeback_ur10e/ridgeback_ur10e.urdf
  srdf: ../robots/ridgeback_ur10e/ridgeback_ur10e.srdf
  group: mobile_manipulator
  end_effector: tool0
problems:
  - {name: mm_passage, folder: scenarios/mm_passage}
  - {name: mm_deep_shelf, folder: scenarios/mm_deep_shelf}
  - {name: mm_table, folder: scenarios/mm_table}
  - {name: mm_warehouse, folder: scenarios/mm_warehouse}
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
  # Velocities come from the URDF; UR publishes no per-joint acceleration limits, so every joint uses
  # default_acceleration (rad/s^2, m/s^2 for the base).
  default_acceleration: 5
output: ../build/results/full_mobile
