# The default demo benchmark (scripts/run_demo.sh): Panda in a shelf, the first five queries of the generated
# panda_shelf set (run_demo.sh passes --problems 5), MGS against RRTConnect, BiTRRT and PRM, 2 s per run,
# 2 runs per query and 2 perturbed copies of every query: a few minutes on two cores. Paths are relative to
# this file (docs/benchmark.md).
robot:
  urdf: ../robots/panda/panda_mesh.urdf   # the vendor's meshes (numbers count on meshed robots)
  packages: {panda: ../robots/panda}
  srdf: ../robots/panda/panda.srdf
  group: panda_arm
  end_effector: panda_hand
problems:
  - {name: panda_shelf, folder: scenarios/panda_shelf}
planners:
  - {name: MGS}
  - {name: RRTConnect}
  - {name: BiTRRT}
  - {name: PRM}
time_limit: 2
runs: 2
# See tiny/tiny.yaml: same motion-check density, OMPL-like segment lengths for BiTRRT's connection range.
valid_segment_count_factor: 8
# As in the scenario configurations: 1 cm link padding while planning, paths re-checked against the real shapes.
padding: 0.01
perturbation: {count: 2, size: 0.03, seed: 1}
time_parameterization:
  dt: 0.1
  # Franka Emika's published joint acceleration limits (rad/s^2); velocities come from the URDF.
  acceleration_limits: {panda_joint1: 15, panda_joint2: 7.5, panda_joint3: 10, panda_joint4: 12.5,
                        panda_joint5: 15, panda_joint6: 20, panda_joint7: 20}
output: ../build/demo_results
