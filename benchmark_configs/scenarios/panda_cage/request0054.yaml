group_name: panda_arm
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1]
    position: [0.292688, 0.039254, 0.434806, -1.07228, -0.018474, 1.107963, 0.839474, 0.035]
goal_constraints:
  - name: ""
    joint_constraints:
      - joint_name: panda_joint1
        position: -1.414631
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1.0
      - joint_name: panda_joint2
        position: -1.018278
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1.0
      - joint_name: panda_joint3
        position: 1.585878
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1.0
      - joint_name: panda_joint4
        position: -2.187753
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1.0
      - joint_name: panda_joint5
        position: 0.229793
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1.0
      - joint_name: panda_joint6
        position: 3.621511
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1.0
      - joint_name: panda_joint7
        position: 1.724918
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
