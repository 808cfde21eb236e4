group_name: panda_arm
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1]
    position: [0.051381, 0.178513, -0.588124, -0.984675, 0.108836, 1.135965, -0.903338, 0.035]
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
            - position: {x: 0.578071, y: -0.328263, z: 0.352293}
              orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        weight: 1.0
    orientation_constraints:
      - header: {frame_id: panda_link0}
        link_name: panda_hand
        orientation: {x: 0.704479461698534, y: 0.0609056819739368, z: 0.6993568297007262, w: 0.10439928495532469}
        absolute_x_axis_tolerance: 0.05
        absolute_y_axis_tolerance: 0.05
        absolute_z_axis_tolerance: 0.05
        weight: 1.0
allowed_planning_time: 5.0
planner_id: ""
num_planning_attempts: 1
