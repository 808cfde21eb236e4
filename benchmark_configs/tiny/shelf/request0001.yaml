# tiny shelf query 1: ready to the lower compartment (hand-made, states checked valid)
group_name: panda_arm
allowed_planning_time: 5
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [0, -0.785398, 0, -2.35619, 0, 1.5708, 0.785398]
goal_constraints:
  - name: goal
    joint_constraints:
      - {joint_name: panda_joint1, position: -0.3369, tolerance_above: 0.0001, tolerance_below: 0.0001, weight: 1}
      - {joint_name: panda_joint2, position: 0.3513, tolerance_above: 0.0001, tolerance_below: 0.0001, weight: 1}
      - {joint_name: panda_joint3, position: 0.0573, tolerance_above: 0.0001, tolerance_below: 0.0001, weight: 1}
      - {joint_name: panda_joint4, position: -1.8885, tolerance_above: 0.0001, tolerance_below: 0.0001, weight: 1}
      - {joint_name: panda_joint5, position: -2.8616, tolerance_above: 0.0001, tolerance_below: 0.0001, weight: 1}
      - {joint_name: panda_joint6, position: 2.3125, tolerance_above: 0.0001, tolerance_below: 0.0001, weight: 1}
      - {joint_name: panda_joint7, position: -2.5345, tolerance_above: 0.0001, tolerance_below: 0.0001, weight: 1}
