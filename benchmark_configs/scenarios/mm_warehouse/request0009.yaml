group_name: mobile_manipulator
start_state:
  joint_state:
    name: [base_x, base_y, base_theta, shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [-1.730817, -0.417123, -1.210309, 2.950293, -1.22015, 0.883418, -2.804884, -1.533835, -1.843956]
goal_constraints:
  - name: ""
    joint_constraints:
      - joint_name: base_x
        position: 0.428889
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1.0
      - joint_name: base_y
        position: 0.557566
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1.0
      - joint_name: base_theta
        position: 2.042171
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1.0
      - joint_name: shoulder_pan_joint
        position: 3.298669
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1.0
      - joint_name: shoulder_lift_joint
        position: -1.089424
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1.0
      - joint_name: elbow_joint
        position: 1.430801
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1.0
      - joint_name: wrist_1_joint
        position: -3.483011
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1.0
      - joint_name: wrist_2_joint
        position: -2.300204
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1.0
      - joint_name: wrist_3_joint
        position: -1.956554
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
