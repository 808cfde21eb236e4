group_name: mobile_manipulator
start_state:
  joint_state:
    name: [base_x, base_y, base_theta, shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [-0.001776, 0.771829, -1.132309, 3.536996, -1.423602, 1.298226, -1.445447, -1.570797, -1.28251]
goal_constraints:
  - name: ""
    joint_constraints:
      []
    position_constraints:
      - header: {frame_id: odom}
        link_name: tool0
        target_point_offset: {x: 0.0, y: 0.0, z: 0.0}
        constraint_region:
          primitives:
            - type: sphere
              dimensions: [0.01]
          primitive_poses:
            - position: {x: -0.576709, y: -0.150807, z: 1.024865}
              orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        weight: 1.0
    orientation_constraints:
      - header: {frame_id: odom}
        link_name: tool0
        orientation: {x: -0.9763611428708476, y: -0.2161455959714084, z: -1.0719999998581966e-06, w: 5.739999999240717e-06}
        absolute_x_axis_tolerance: 0.05
        absolute_y_axis_tolerance: 0.05
        absolute_z_axis_tolerance: 0.05
        weight: 1.0
allowed_planning_time: 5.0
planner_id: ""
num_planning_attempts: 1
