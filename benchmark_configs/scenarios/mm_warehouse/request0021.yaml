group_name: mobile_manipulator
start_state:
  joint_state:
    name: [base_x, base_y, base_theta, shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [0.328789, 0.304077, 1.334113, 2.397258, -1.210761, 1.812693, -0.601941, 0.69377, 1.242241]
goal_constraints:
  - name: ""
    joint_constraints:
      - joint_name: base_x
        position: -1.278938
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1.0
      - joint_name: base_y
        position: -0.135746
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1.0
      - joint_name: base_theta
        position: -1.356359
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1.0
      - joint_name: shoulder_pan_joint
        position: 3.39574
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1.0
      - joint_name: shoulder_lift_joint
        position: -0.928765
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1.0
      - joint_name: elbow_joint
        position: 0.99731
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1.0
      - joint_name: wrist_1_joint
        position: -3.210144
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1.0
      - joint_name: wrist_2_joint
        position: -1.979233
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1.0
      - joint_name: wrist_3_joint
        position: -1.642646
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
