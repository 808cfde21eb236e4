<?xml version="1.0" ?>
<!-- Written for ompl_mgs's loader tests, in the form of the PR2's description: a floating joint from the
     world (axis zero: urdfdom ignores it there), casters with a <safety_controller> that has only k_velocity,
     <calibration rising/falling> and <dynamics>, old-style <transmission type=...> elements, top-level
     materials (colour and texture) referred to by the visuals, <verbose> inside a collision, a Collada
     collision mesh in millimetres, and a gripper finger that mimics the other. -->
<robot name="pr2" xmlns:controller="http://playerstage.sourceforge.net/gazebo/xmlschema/#controller">
  <material name="Blue">
    <color rgba="0.0 0.0 0.8 1.0"/>
  </material>
  <material name="Caster">
    <texture filename="package://pr2_description/materials/textures/pr2_caster_texture.png"/>
  </material>
  <link name="world"/>
  <joint name="world_joint" type="floating">
    <parent link="world"/>
    <child link="base_footprint"/>
    <axis xyz="0 0 0"/>
  </joint>
  <link name="base_footprint">
    <collision>
      <origin rpy="0 0 0" xyz="0 0 0.071"/>
      <geometry>
        <box size="0.05 0.05 0.001"/>
      </geometry>
    </collision>
  </link>
  <joint name="base_footprint_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 0.051"/>
    <child link="base_link"/>
    <parent link="base_footprint"/>
  </joint>
  <link name="base_link">
    <visual>
      <geometry>
        <mesh filename="package://pr2_description/meshes/base_v0/base.dae"/>
      </geometry>
      <material name="Blue"/>
    </visual>
    <collision>
      <origin rpy="0 0 0" xyz="0 0 0.1"/>
      <geometry>
        <mesh filename="package://pr2_description/meshes/cube_mm.dae" scale="6.5 6.5 2"/>
      </geometry>
      <verbose value="Yes"/>
    </collision>
  </link>
  <gazebo reference="base_link">
    <material>Gazebo/White</material>
    <selfCollide>false</selfCollide>
  </gazebo>
  <link name="fl_caster_rotation_link">
    <visual>
      <geometry>
        <mesh filename="package://pr2_description/meshes/base_v0/caster.stl"/>
      </geometry>
      <material name="Caster"/>
    </visual>
    <collision>
      <geometry>
        <sphere radius="0.05"/>
      </geometry>
    </collision>
  </link>
  <joint name="fl_caster_rotation_joint" type="continuous">
    <axis xyz="0 0 1"/>
    <limit effort="6.5" velocity="10"/>
    <safety_controller k_velocity="10"/>
    <calibration rising="-0.785398163397"/>
    <dynamics damping="1.0" friction="0.0"/>
    <origin rpy="0 0 0" xyz="0.2246 0.2246 0.0282"/>
    <parent link="base_link"/>
    <child link="fl_caster_rotation_link"/>
  </joint>
  <transmission name="fl_caster_rotation_trans" type="pr2_mechanism_model/SimpleTransmission">
    <actuator name="fl_caster_rotation_motor"/>
    <joint name="fl_caster_rotation_joint"/>
    <mechanicalReduction>-79.2380952381</mechanicalReduction>
  </transmission>
  <link name="torso_lift_link">
    <collision>
      <origin rpy="0 0 0" xyz="-0.1 0 -0.0885"/>
      <geometry>
        <box size="0.3 0.6 0.2"/>
      </geometry>
    </collision>
  </link>
  <joint name="torso_lift_joint" type="prismatic">
    <axis xyz="0 0 1"/>
    <limit effort="10000" lower="0.0" upper="0.33" velocity="0.013"/>
    <safety_controller k_position="100" k_velocity="2000000" soft_lower_limit="0.0115" soft_upper_limit="0.3195"/>
    <calibration falling="0.00536"/>
    <dynamics damping="20000.0"/>
    <origin rpy="0 0 0" xyz="-0.05 0 0.739675"/>
    <parent link="base_link"/>
    <child link="torso_lift_link"/>
  </joint>
  <link name="r_shoulder_pan_link"/>
  <joint name="r_shoulder_pan_joint" type="revolute">
    <axis xyz="0 0 1"/>
    <limit effort="30" lower="-2.2853981634" upper="0.714601836603" velocity="2.088"/>
    <safety_controller k_position="100" k_velocity="10" soft_lower_limit="-2.1353981634" soft_upper_limit="0.564601836603"/>
    <calibration rising="-0.785398163397"/>
    <dynamics damping="10.0"/>
    <origin rpy="0 0 0" xyz="0 -0.188 0"/>
    <parent link="torso_lift_link"/>
    <child link="r_shoulder_pan_link"/>
  </joint>
  <link name="r_gripper_l_finger_link">
    <collision>
      <origin rpy="0 0 0" xyz="0.04 0 0"/>
      <geometry>
        <box size="0.08 0.02 0.02"/>
      </geometry>
    </collision>
  </link>
  <joint name="r_gripper_l_finger_joint" type="revolute">
    <axis xyz="0 0 1"/>
    <origin rpy="0 0 0" xyz="0.4 0.01 0"/>
    <limit effort="1000.0" lower="0.0" upper="0.548" velocity="0.5"/>
    <dynamics damping="0.2"/>
    <parent link="r_shoulder_pan_link"/>
    <child link="r_gripper_l_finger_link"/>
  </joint>
  <link name="r_gripper_r_finger_link">
    <collision>
      <origin rpy="0 0 0" xyz="0.04 0 0"/>
      <geometry>
        <box size="0.08 0.02 0.02"/>
      </geometry>
    </collision>
  </link>
  <joint name="r_gripper_r_finger_joint" type="revolute">
    <axis xyz="0 0 -1"/>
    <origin rpy="0 0 0" xyz="0.4 -0.01 0"/>
    <limit effort="1000.0" lower="0.0" upper="0.548" velocity="0.5"/>
    <mimic joint="r_gripper_l_finger_joint" multiplier="1" offset="0"/>
    <dynamics damping="0.2"/>
    <parent link="r_shoulder_pan_link"/>
    <child link="r_gripper_r_finger_link"/>
  </joint>
  <transmission name="r_gripper_trans" type="pr2_mechanism_model/PR2GripperTransmission">
    <actuator name="r_gripper_motor"/>
    <gap_joint L0="0.0375528" a="0.0683698" b="0.0433849" gear_ratio="40.095" h="0.0" mechanical_reduction="1.0" name="r_gripper_joint" phi0="0.518518122146" r="0.0915" screw_reduction="0.004" t0="-0.0001914" theta0="0.0628824676201"/>
    <passive_joint name="r_gripper_l_finger_joint"/>
  </transmission>
</robot>
