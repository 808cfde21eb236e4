# The smallest end-to-end benchmark: Panda, the hand-made shelf queries of shelf/, three planners, one run of
# one second each. tests/programs/mgs_benchmark_tiny.sh runs it with --problems 2.
robot:
  urdf: ../../robots/panda/panda.urdf
  srdf: ../../robots/panda/panda.srdf
  group: panda_arm
  end_effector: panda_hand
problems:
  - {name: shelf, folder: shelf}
planners:
  - {name: MGS}
  - {name: RRTConnect}
  - {name: BiTRRT}
time_limit: 1
# Check motions in 8-step segments of 8 degrees instead of 1-degree segments (same states checked): BiTRRT only
# tries to connect its trees closer than 10 segments, which at 1 degree it almost never does.
valid_segment_count_factor: 8
runs: 1
time_parameterization:
  dt: 0.1
  # Franka Emika's published joint acceleration limits (rad/s^2); velocities come from the URDF.
  acceleration_limits: {panda_joint1: 15, panda_joint2: 7.5, panda_joint3: 10, panda_joint4: 12.5,
                        panda_joint5: 15, panda_joint6: 20, panda_joint7: 20}
output: ../../build/tiny_results
