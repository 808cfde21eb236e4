# tiny shelf query 4: upper to lower compartment (hand-made, states checked valid)
group_name: panda_arm
allowed_planning_time: 5
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [-0.46, 0.7157, 1.3061, -1.2158, 0.2175, 3.6516, -2.0854]
goal_constraints:
  - name: goal
    joint_constraints:
      - {joint_name: panda_joint1, position: 1.0706, tolerance_above: 0.0001, tolerance_below: 0.0001, weight: 1}
      - {joint_name: panda_joint2, position: 1.6525, tolerance_above: 0.0001, tolerance_below: 0.0001, weight: 1}
      - {joint_name: panda_joint3, position: -1.5495, tolerance_above: 0.0001, tolerance_below: 0.0001, weight: 1}
      - {joint_name: panda_joint4, position: -1.8372, tolerance_above: 0.0001, tolerance_below: 0.0001, weight: 1}
      - {joint_name: panda_joint5, position: 0.1934, tolerance_above: 0.0001, tolerance_below: 0.0001, weight: 1}
      - {joint_name: panda_joint6, position: 3.6312, tolerance_above: 0.0001, tolerance_below: 0.0001, weight: 1}
      - {joint_name: panda_joint7, position: 0.6865, tolerance_above: 0.0001, tolerance_below: 0.0001, weight: 1}
