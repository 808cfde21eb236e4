# FOCAL's heuristic in MGS's anchor (the three scenarios of Panda, joint goals): the paper's end-effector distance
# (task), joint distance (joint), and the two summed (task_joint), beside weighted A*, in one run:
#   build/release/bin/mgs_benchmark benchmark_configs/micro/focal_heuristic_panda.yaml --problems 8
robot:
  urdf: ../../robots/panda/panda.urdf
  srdf: ../../robots/panda/panda.srdf
  group: panda_arm
  end_effector: panda_hand
problems:
  - {name: panda_shelf, folder: ../scenarios/panda_shelf}
  - {name: panda_bin, folder: ../scenarios/panda_bin}
  - {name: panda_cage, folder: ../scenarios/panda_cage}
planners:
  - {name: MGS, label: MGS_focal_task, params: {focal_heuristic: task}}
  - {name: MGS, label: MGS_focal_joint, params: {focal_heuristic: joint}}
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
  # Franka Emika's published joint acceleration limits (rad/s^2); velocities come from the URDF.
  acceleration_limits: {panda_joint1: 15, panda_joint2: 7.5, panda_joint3: 10, panda_joint4: 12.5,
                        panda_joint5: 15, panda_joint6: 20, panda_joint7: 20}
output: ../../build/results/focal_heuristic_panda
