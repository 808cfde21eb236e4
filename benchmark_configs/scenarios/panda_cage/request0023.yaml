group_name: panda_arm
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1]
    position: [0.122933, -0.103221, -0.148922, -1.301945, -0.016405, 1.199912, 0.137779, 0.035]
goal_constraints:
  - name: ""
    joint_constraints:
      - joint_name: panda_joint1
        position: -1.040029
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1.0
      - joint_name: panda_joint2
        position: -1.7628
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1.0
      - joint_name: panda_joint3
        position: 1.78059
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1.0
      - joint_name: panda_joint4
        position: -2.700243
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1.0
      - joint_name: panda_joint5
        position: 0.07967
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1.0
      - joint_name: panda_joint6
        position: 3.568122
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1.0
      - joint_name: panda_joint7
        position: 2.453526
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1.0
    position_constraints:
      []
    orientation_constraints:
      []
allowed_planning_time: 5.0
planner_id: ""
num_planning_attempts: 1
