# tiny shelf query 3: lower to upper compartment (hand-made, states checked valid)
group_name: panda_arm
allowed_planning_time: 5
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [0.7254, 0.9172, -1.0906, -1.6662, -0.8527, 3.6623, 2.2767]
goal_constraints:
  - name: goal
    joint_constraints:
      - {joint_name: panda_joint1, position: 0.8073, tolerance_above: 0.0001, tolerance_below: 0.0001, weight: 1}
      - {joint_name: panda_joint2, position: 0.6674, tolerance_above: 0.0001, tolerance_below: 0.0001, weight: 1}
      - {joint_name: panda_joint3, position: -1.5006, tolerance_above: 0.0001, tolerance_below: 0.0001, weight: 1}
      - {joint_name: panda_joint4, position: -1.3905, tolerance_above: 0.0001, tolerance_below: 0.0001, weight: 1}
      - {joint_name: panda_joint5, position: -1.1071, tolerance_above: 0.0001, tolerance_below: 0.0001, weight: 1}
      - {joint_name: panda_joint6, position: 3.737, tolerance_above: 0.0001, tolerance_below: 0.0001, weight: 1}
      - {joint_name: panda_joint7, position: -0.029, tolerance_above: 0.0001, tolerance_below: 0.0001, weight: 1}
