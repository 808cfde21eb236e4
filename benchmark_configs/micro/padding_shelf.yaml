# Link padding 0.01 m on the first panda_shelf queries regenerated with start/goal clearance 0.012 (docs/benchmark.md,
# "Padding"). Generate the problems first (the committed sets have no clearance):
#   build/bin/tool_make_scenarios --out build/scenarios_c012 --scenario panda_shelf --queries 10 --seed 1 --clearance 0.012
# then: build/bin/mgs_benchmark benchmark_configs/micro/padding_shelf.yaml
robot:
  urdf: ../../robots/panda/panda.urdf
  srdf: ../../robots/panda/panda.srdf
  group: panda_arm
  end_effector: panda_hand
problems:
  - {name: panda_shelf, folder: ../../build/scenarios_c012/panda_shelf}
planners:
  - {name: MGS}
  - {name: RRTConnect}
time_limit: 5
runs: 1
seed: 1
valid_segment_count_factor: 8
padding: 0.01
time_parameterization:
  dt: 0.1
  acceleration_limits: {panda_joint1: 15, panda_joint2: 7.5, panda_joint3: 10, panda_joint4: 12.5,
                        panda_joint5: 15, panda_joint6: 20, panda_joint7: 20}
output: ../../build/results/padding_shelf
