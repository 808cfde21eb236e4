group_name: mobile_manipulator
start_state:
  joint_state:
    name: [base_x, base_y, base_theta, shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [1.548652, -0.221125, 2.497704, 3.132984, -1.072132, 1.036558, -1.535242, -1.570797, 1.450673]
goal_constraints:
  - name: ""
    joint_constraints:
      - joint_name: base_x
        position: -1.154629
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1.0
      - joint_name: base_y
        position: -0.59771
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1.0
      - joint_name: base_theta
        position: 0.301306
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1.0
      - joint_name: shoulder_pan_joint
        position: 3.218541
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1.0
      - joint_name: shoulder_lift_joint
        position: -1.344012
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1.0
      - joint_name: elbow_joint
        position: 1.372069
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1.0
      - joint_name: wrist_1_joint
        position: -1.598858
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1.0
      - joint_name: wrist_2_joint
        position: -1.570796
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1.0
      - joint_name: wrist_3_joint
        position: -0.489892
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
