# tiny shelf query 2: ready to the upper compartment (hand-made, states checked valid)
group_name: panda_arm
allowed_planning_time: 5
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [0, -0.785398, 0, -2.35619, 0, 1.5708, 0.785398]
goal_constraints:
  - name: goal
    joint_constraints:
      - {joint_name: panda_joint1, position: 0.454, tolerance_above: 0.0001, tolerance_below: 0.0001, weight: 1}
      - {joint_name: panda_joint2, position: 0.0909, tolerance_above: 0.0001, tolerance_below: 0.0001, weight: 1}
      - {joint_name: panda_joint3, position: -0.6723, tolerance_above: 0.0001, tolerance_below: 0.0001, weight: 1}
      - {joint_name: panda_joint4, position: -1.6173, tolerance_above: 0.0001, tolerance_below: 0.0001, weight: 1}
      - {joint_name: panda_joint5, position: -1.7567, tolerance_above: 0.0001, tolerance_below: 0.0001, weight: 1}
      - {joint_name: panda_joint6, position: 2.8366, tolerance_above: 0.0001, tolerance_below: 0.0001, weight: 1}
      - {joint_name: panda_joint7, position: -1.01, tolerance_above: 0.0001, tolerance_below: 0.0001, weight: 1}
