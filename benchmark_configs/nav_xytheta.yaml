# x-y-theta navigation: the Ridgeback base (group "base", arm tucked) in a room divided by walls with doors,
# shelves and tables; 100 generated queries (benchmark_configs/scenarios/nav_xytheta, docs/scenarios.md).
robot:
  urdf: ../robots/ridgeback_ur10e/ridgeback_ur10e.urdf
  srdf: ../robots/ridgeback_ur10e/ridgeback_ur10e.srdf
  group: base
  end_effector: tool0
problems:
  - {name: nav_xytheta, folder: scenarios/nav_xytheta}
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
output: ../build/results/nav_xytheta
