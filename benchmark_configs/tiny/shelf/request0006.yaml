# tiny shelf query 6: ready to a pose goal, the hand in the lower compartment
# (hand-made; the target is the hand pose of the goal of query 1, which is valid)
group_name: panda_arm
allowed_planning_time: 5
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [0, -0.785398, 0, -2.35619, 0, 1.5708, 0.785398]
goal_constraints:
  - name: pose_goal
    position_constraints:
      - header: {frame_id: panda_link0}
        link_name: panda_hand
        target_point_offset: {x: 0, y: 0, z: 0}
        constraint_region:
          primitives:
            - {type: sphere, dimensions: [0.01]}
          primitive_poses:
            - {position: {x: 0.63, y: -0.1894, z: 0.3577}, orientation: {x: 0, y: 0, z: 0, w: 1}}
        weight: 1
    orientation_constraints:
      - header: {frame_id: panda_link0}
        link_name: panda_hand
        orientation: {x: 0.633107, y: -0.180273, z: 0.735366, w: 0.16098}
        absolute_x_axis_tolerance: 0.05
        absolute_y_axis_tolerance: 0.05
        absolute_z_axis_tolerance: 0.05
        weight: 1
