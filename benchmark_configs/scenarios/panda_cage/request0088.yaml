group_name: panda_arm
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1]
    position: [-0.129721, -0.189846, 0.335792, -1.560082, 0.063362, 1.380982, 1.765051, 0.035]
goal_constraints:
  - name: ""
    joint_constraints:
      - joint_name: panda_joint1
        position: -1.76281
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1.0
      - joint_name: panda_joint2
        position: -1.409816
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1.0
      - joint_name: panda_joint3
        position: 1.698715
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1.0
      - joint_name: panda_joint4
        position: -2.083949
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1.0
      - joint_name: panda_joint5
        position: 0.223729
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1.0
      - joint_name: panda_joint6
        position: 3.712862
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1.0
      - joint_name: panda_joint7
        position: 1.724607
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
