group_name: panda_arm
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1]
    position: [0.402919, -0.148017, -0.031634, -1.242081, -0.00525, 1.094147, -0.319903, 0.035]
goal_constraints:
  - name: ""
    joint_constraints:
      - joint_name: panda_joint1
        position: -1.493804
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1.0
      - joint_name: panda_joint2
        position: -1.139291
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1.0
      - joint_name: panda_joint3
        position: 1.548164
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1.0
      - joint_name: panda_joint4
        position: -2.095094
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1.0
      - joint_name: panda_joint5
        position: -0.016471
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1.0
      - joint_name: panda_joint6
        position: 3.633707
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1.0
      - joint_name: panda_joint7
        position: 1.64533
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
