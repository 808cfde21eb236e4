# The same root-selection ablation on the four Ridgeback + UR10e scenarios (joint goals).
#   mgs_benchmark benchmark_configs/ablation_mm.yaml --problems 3 --runs 1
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
  - {name: MGS, label: MGS_retreat}  # the default on a robot: the goal and its hand retreat
  - {name: MGS, label: MGS_workspace, params: {root_selection: workspace}}  # the paper's attractors
  - {name: MGS, label: MGS_goal, params: {root_selection: goal}}
  - {name: MGS, label: MGS_none, params: {root_selection: none}}
  - {name: WAStar, params: {weight: 50}}  # the paper's w = 50, as MGS's epsilon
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
output: ../build/results/ablation_mm
