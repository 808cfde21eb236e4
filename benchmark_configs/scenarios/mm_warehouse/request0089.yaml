group_name: mobile_manipulator
start_state:
  joint_state:
    name: [base_x, base_y, base_theta, shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [-0.824821, 0.319536, 2.099241, 3.286537, -0.888335, 1.188131, -3.441395, -2.087321, -1.712387]
goal_constraints:
  - name: ""
    joint_constraints:
      - joint_name: base_x
        position: 1.893623
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1.0
      - joint_name: base_y
        position: -1.28194
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1.0
      - joint_name: base_theta
        position: 0.40714
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1.0
      - joint_name: shoulder_pan_joint
        position: 3.764819
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1.0
      - joint_name: shoulder_lift_joint
        position: -1.406548
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1.0
      - joint_name: elbow_joint
        position: 1.303976
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1.0
      - joint_name: wrist_1_joint
        position: -1.468226
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1.0
      - joint_name: wrist_2_joint
        position: -1.570796
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1.0
      - joint_name: wrist_3_joint
        position: -1.659239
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
