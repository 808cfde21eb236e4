# Issue 5: MGS overhead against the number of sub-graphs m on the Panda scenarios. The ratio
# (time_connect + time_merge + time_bookkeeping) / time_expand comes from MGS's run properties:
#   mgs_benchmark benchmark_configs/overhead_panda.yaml --problems 3 --runs 1
#   /usr/bin/python3 scripts/benchmark_overhead.py build/results/overhead_panda/results.db
robot:
  urdf: ../robots/panda/panda.urdf
  srdf: ../robots/panda/panda.srdf
  group: panda_arm
  end_effector: panda_hand
problems:
  - {name: panda_shelf, folder: scenarios/panda_shelf}
  - {name: panda_bin, folder: scenarios/panda_bin}
  - {name: panda_cage, folder: scenarios/panda_cage}
planners:
  - {name: MGS, label: MGS_m1, params: {max_subgraphs: 1}}
  - {name: MGS, label: MGS_m2, params: {max_subgraphs: 2}}
  - {name: MGS, label: MGS_m5, params: {max_subgraphs: 5}}
  - {name: MGS, label: MGS_m10, params: {max_subgraphs: 10}}
  - {name: MGS, label: MGS_m20, params: {max_subgraphs: 20}}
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
output: ../build/results/overhead_panda
