# tiny shelf query 5: upper to lower, other side (hand-made, states checked valid)
group_name: panda_arm
allowed_planning_time: 5
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [0.454, 0.0909, -0.6723, -1.6173, -1.7567, 2.8366, -1.01]
goal_constraints:
  - name: goal
    joint_constraints:
      - {joint_name: panda_joint1, position: 0.7254, tolerance_above: 0.0001, tolerance_below: 0.0001, weight: 1}
      - {joint_name: panda_joint2, position: 0.9172, tolerance_above: 0.0001, tolerance_below: 0.0001, weight: 1}
      - {joint_name: panda_joint3, position: -1.0906, tolerance_above: 0.0001, tolerance_below: 0.0001, weight: 1}
      - {joint_name: panda_joint4, position: -1.6662, tolerance_above: 0.0001, tolerance_below: 0.0001, weight: 1}
      - {joint_name: panda_joint5, position: -0.8527, tolerance_above: 0.0001, tolerance_below: 0.0001, weight: 1}
      - {joint_name: panda_joint6, position: 3.6623, tolerance_above: 0.0001, tolerance_below: 0.0001, weight: 1}
      - {joint_name: panda_joint7, position: 2.2767, tolerance_above: 0.0001, tolerance_below: 0.0001, weight: 1}
