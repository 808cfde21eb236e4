group_name: panda_arm
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1]
    position: [-0.599288, 0.562162, 1.376817, -1.888088, -2.361287, 2.033973, 2.8973, 0.035]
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
            - position: {x: 0.580778, y: 0.128185, z: 0.732609}
              orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        weight: 1.0
    orientation_constraints:
      - header: {frame_id: panda_link0}
        link_name: panda_hand
        orientation: {x: -0.6826483058666114, y: 0.1843347379639812, z: -0.6606524748709093, w: 0.25209185295074155}
        absolute_x_axis_tolerance: 0.05
        absolute_y_axis_tolerance: 0.05
        absolute_z_axis_tolerance: 0.05
        weight: 1.0
allowed_planning_time: 5.0
planner_id: ""
num_planning_attempts: 1
