group_name: panda_arm
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1]
    position: [0.215934, 0.238435, 0.712697, -1.849528, -0.172752, 2.025456, 1.675318, 0.035]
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
            - position: {x: 0.695884, y: -0.144212, z: 0.078323}
              orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        weight: 1.0
    orientation_constraints:
      - header: {frame_id: panda_link0}
        link_name: panda_hand
        orientation: {x: 0.9919278941509836, y: -0.126803205019301, z: 1.4220000002164456e-06, w: 7.800000001187255e-08}
        absolute_x_axis_tolerance: 0.05
        absolute_y_axis_tolerance: 0.05
        absolute_z_axis_tolerance: 0.05
        weight: 1.0
allowed_planning_time: 5.0
planner_id: ""
num_planning_attempts: 1
