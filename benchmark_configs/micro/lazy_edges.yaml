# Lazy edge evaluation (lazy_edges) against eager checking, side by side in one run (docs/mgs.md):
#   build-lazy/bin/mgs_benchmark benchmark_configs/micro/lazy_edges.yaml --problems 3 --runs 1
#   sqlite3 build-lazy/results/lazy_edges/results.db (queries in docs/mgs.md, "Lazy edges")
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
  - {name: MGS, label: MGS_lazy, params: {lazy_edges: 1, lazy_connect: 1}}
  - {name: MGS, label: MGS_lazy_anchor, params: {lazy_edges: 1, lazy_connect: 0}}
  - {name: MGS, label: MGS_eager, params: {lazy_edges: 0}}
  - {name: WAStar, label: WAStar_lazy, params: {lazy_edges: 1}}
  - {name: WAStar, label: WAStar_eager, params: {lazy_edges: 0}}
time_limit: 5
runs: 1
# As overhead_panda.yaml: motions checked in 8-step segments of 8 x the resolution (the same states).
valid_segment_count_factor: 8
time_parameterization:
  dt: 0.1
  acceleration_limits: {panda_joint1: 15, panda_joint2: 7.5, panda_joint3: 10, panda_joint4: 12.5,
                        panda_joint5: 15, panda_joint6: 20, panda_joint7: 20}
output: ../../build-lazy/results/lazy_edges
