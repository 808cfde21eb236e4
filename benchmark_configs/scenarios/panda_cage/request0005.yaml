group_name: panda_arm
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1]
    position: [-0.187703, -0.188989, 0.078315, -1.163338, 0.017759, 0.974994, 1.382298, 0.035]
goal_constraints:
  - name: ""
    joint_constraints:
      - joint_name: panda_joint1
        position: 1.207697
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1.0
      - joint_name: panda_joint2
        position: -1.087974
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1.0
      - joint_name: panda_joint3
        position: -1.367375
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1.0
      - joint_name: panda_joint4
        position: -2.577499
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1.0
      - joint_name: panda_joint5
        position: -0.12909
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1.0
      - joint_name: panda_joint6
        position: 3.670372
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1.0
      - joint_name: panda_joint7
        position: -0.055912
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
