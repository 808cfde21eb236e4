# Root-selection ablation on the Panda scenarios (meshed Panda): MGS with the goal and its hand retreat (the
# default with a robot), with the paper's workspace attractors, with the goal only (bidirectional), with no
# roots (focal search), and weighted A*.
#   mgs_benchmark benchmark_configs/ablation_panda.yaml --problems 4 --runs 1
robot:
  urdf: ../robots/panda/panda_mesh.urdf   # the vendor's meshes (numbers count on meshed robots)
  packages: {panda: ../robots/panda}
  srdf: ../robots/panda/panda.srdf
  group: panda_arm
  end_effector: panda_hand
problems:
  - {name: panda_shelf, folder: scenarios/panda_shelf}
  - {name: panda_bin, folder: scenarios/panda_bin}
  - {name: panda_cage, folder: scenarios/panda_cage}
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
  # Franka Emika's published joint acceleration limits (rad/s^2); velocities come from the URDF.
  acceleration_limits: {panda_joint1: 15, panda_joint2: 7.5, panda_joint3: 10, panda_joint4: 12.5,
                        panda_joint5: 15, panda_joint6: 20, panda_joint7: 20}
output: ../build/results/ablation_panda
