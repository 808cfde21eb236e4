group_name: panda_arm
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1]
    position: [1.482619, -1.049884, -1.694397, -1.933612, -0.294936, 3.538944, -0.296205, 0.035]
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
            - position: {x: 0.546598, y: -0.174841, z: 0.961987}
              orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        weight: 1.0
    orientation_constraints:
      - header: {frame_id: panda_link0}
        link_name: panda_hand
        orientation: {x: 0.6896734250228551, y: 0.1560425080051711, z: 0.6831899330226403, w: 0.18235355200604306}
        absolute_x_axis_tolerance: 0.05
        absolute_y_axis_tolerance: 0.05
        absolute_z_axis_tolerance: 0.05
        weight: 1.0
allowed_planning_time: 5.0
planner_id: ""
num_planning_attempts: 1
