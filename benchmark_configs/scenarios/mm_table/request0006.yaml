group_name: mobile_manipulator
start_state:
  joint_state:
    name: [base_x, base_y, base_theta, shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [-0.510714, 0.598575, -1.30107, 3.5303, -1.506319, 1.247371, -1.311851, -1.570796, -1.103242]
goal_constraints:
  - name: ""
    joint_constraints:
      - joint_name: base_x
        position: -0.513882
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1.0
      - joint_name: base_y
        position: -0.824025
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1.0
      - joint_name: base_theta
        position: 1.678696
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1.0
      - joint_name: shoulder_pan_joint
        position: 3.274258
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1.0
      - joint_name: shoulder_lift_joint
        position: -1.469069
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1.0
      - joint_name: elbow_joint
        position: 1.334355
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1.0
      - joint_name: wrist_1_joint
        position: -1.43609
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1.0
      - joint_name: wrist_2_joint
        position: -1.570796
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1.0
      - joint_name: wrist_3_joint
        position: -0.314358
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
