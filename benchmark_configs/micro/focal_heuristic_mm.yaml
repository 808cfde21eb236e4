# FOCAL's heuristic in MGS's anchor (the four scenarios of Ridgeback + UR10e, joint goals): the paper's end-effector distance
# (task), joint distance (joint), and the two summed (task_joint), beside weighted A*, in one run:
#   build/release/bin/mgs_benchmark benchmark_configs/micro/focal_heuristic_mm.yaml --problems 8
robot:
  urdf: ../../robots/ridgeback_ur10e/ridgeback_ur10e.urdf
  srdf: ../../robots/ridgeback_ur10e/ridgeback_ur10e.srdf
  group: mobile_manipulator
  end_effector: tool0
problems:
  - {name: mm_passage, folder: ../scenarios/mm_passage}
  - {name: mm_deep_shelf, folder: ../scenarios/mm_deep_shelf}
  - {name: mm_table, folder: ../scenarios/mm_table}
  - {name: mm_warehouse, folder: ../scenarios/mm_warehouse}
planners:
  - {name: MGS, label: MGS_focal_task, params: {focal_heuristic: task}}
  - {name: MGS, label: MGS_focal_joint, params: {focal_heuristic: joint}}
  - {name: MGS, label: MGS_focal_joint_clear, params: {focal_heuristic: "joint,joint_clear"}}
  - {name: MGS, label: MGS_focal_task_joint, params: {focal_heuristic: task_joint}}
  - {name: WAStar}
time_limit: 5
runs: 1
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
output: ../../build/results/focal_heuristic_mm
