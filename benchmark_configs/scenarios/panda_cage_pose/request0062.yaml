group_name: panda_arm
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1]
    position: [0.218104, -0.004098, 0.208385, -1.145619, 0.000933, 1.141616, 0.597162, 0.035]
goal_constraints:
  - name: ""
    joint_constraints:
      []
    position_constraints:
      - header: {frame_id: panda_link0}
        link_name: panda_hand
        target_point_offset: {x: 0.0, y: 0.0, z: 0.0}
        constraint_region:
          primitives:
            - type: sphere
              dimensions: [0.01]
          primitive_poses:
            - position: {x: 0.489306, y: 0.217044, z: 0.444825}
              orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        weight: 1.0
    orientation_constraints:
      - header: {frame_id: panda_link0}
        link_name: panda_hand
        orientation: {x: -0.6943442925961953, y: 0.13377313092220255, z: -0.7067602795889747, w: 0.021923958987249845}
        absolute_x_axis_tolerance: 0.05
        absolute_y_axis_tolerance: 0.05
        absolute_z_axis_tolerance: 0.05
        weight: 1.0
allowed_planning_time: 5.0
planner_id: ""
num_planning_attempts: 1
