<?xml version="1.0" encoding="utf-8"?>
<!-- Written for ompl_mgs's loader tests, in the form of kortex_description's 7-dof Gen3 arm with a
     Robotiq 2F-85 style gripper: continuous joints whose <limit> has only effort and velocity, rpy values
     with round-off residue, collision meshes with an upper-case .STL extension, a gripper whose knuckles
     and fingers mimic one joint (multipliers 1 and -1, an offset, a mimic of a mimic). -->
<robot name="gen3_robotiq_2f_85">
  <link name="base_link">
    <inertial>
      <origin xyz="-0.000648 -0.000166 0.084487" rpy="0 0 0"/>
      <mass value="1.697"/>
      <inertia ixx="0.004622" ixy="9E-06" ixz="6E-05" iyy="0.004495" iyz="9E-06" izz="0.002079"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="package://kortex_description/arms/gen3/7dof/meshes/base_link.STL"/></geometry>
      <material name=""><color rgba="0.75294 0.75294 0.75294 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <geometry><mesh filename="package://kortex_description/meshes/CUBE_ASCII.STL" scale="0.09 0.09 0.1"/></geometry>
    </collision>
  </link>
  <link name="Shoulder_Link">
    <inertial>
      <origin xyz="-0.000648 -0.000166 0.084487" rpy="0 0 0"/>
      <mass value="1.697"/>
      <inertia ixx="0.004622" ixy="9E-06" ixz="6E-05" iyy="0.004495" iyz="9E-06" izz="0.002079"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="package://kortex_description/arms/gen3/7dof/meshes/Shoulder_Link.STL"/></geometry>
      <material name=""><color rgba="0.75294 0.75294 0.75294 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <geometry><mesh filename="package://kortex_description/meshes/CUBE_ASCII.STL" scale="0.09 0.09 0.1"/></geometry>
    </collision>
  </link>
  <link name="HalfArm1_Link">
    <inertial>
      <origin xyz="-0.000648 -0.000166 0.084487" rpy="0 0 0"/>
      <mass value="1.697"/>
      <inertia ixx="0.004622" ixy="9E-06" ixz="6E-05" iyy="0.004495" iyz="9E-06" izz="0.002079"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="package://kortex_description/arms/gen3/7dof/meshes/HalfArm1_Link.STL"/></geometry>
      <material name=""><color rgba="0.75294 0.75294 0.75294 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <geometry><mesh filename="package://kortex_description/meshes/CUBE_ASCII.STL" scale="0.09 0.09 0.1"/></geometry>
    </collision>
  </link>
  <link name="HalfArm2_Link">
    <inertial>
      <origin xyz="-0.000648 -0.000166 0.084487" rpy="0 0 0"/>
      <mass value="1.697"/>
      <inertia ixx="0.004622" ixy="9E-06" ixz="6E-05" iyy="0.004495" iyz="9E-06" izz="0.002079"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="package://kortex_description/arms/gen3/7dof/meshes/HalfArm2_Link.STL"/></geometry>
      <material name=""><color rgba="0.75294 0.75294 0.75294 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <geometry><mesh filename="package://kortex_description/meshes/CUBE_ASCII.STL" scale="0.09 0.09 0.1"/></geometry>
    </collision>
  </link>
  <link name="ForeArm_Link">
    <inertial>
      <origin xyz="-0.000648 -0.000166 0.084487" rpy="0 0 0"/>
      <mass value="1.697"/>
      <inertia ixx="0.004622" ixy="9E-06" ixz="6E-05" iyy="0.004495" iyz="9E-06" izz="0.002079"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="package://kortex_description/arms/gen3/7dof/meshes/ForeArm_Link.STL"/></geometry>
      <material name=""><color rgba="0.75294 0.75294 0.75294 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <geometry><mesh filename="package://kortex_description/meshes/CUBE_ASCII.STL" scale="0.09 0.09 0.1"/></geometry>
    </collision>
  </link>
  <link name="SphericalWrist1_Link">
    <inertial>
      <origin xyz="-0.000648 -0.000166 0.084487" rpy="0 0 0"/>
      <mass value="1.697"/>
      <inertia ixx="0.004622" ixy="9E-06" ixz="6E-05" iyy="0.004495" iyz="9E-06" izz="0.002079"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="package://kortex_description/arms/gen3/7dof/meshes/SphericalWrist1_Link.STL"/></geometry>
      <material name=""><color rgba="0.75294 0.75294 0.75294 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <geometry><mesh filename="package://kortex_description/meshes/CUBE_ASCII.STL" scale="0.09 0.09 0.1"/></geometry>
    </collision>
  </link>
  <link name="SphericalWrist2_Link">
    <inertial>
      <origin xyz="-0.000648 -0.000166 0.084487" rpy="0 0 0"/>
      <mass value="1.697"/>
      <inertia ixx="0.004622" ixy="9E-06" ixz="6E-05" iyy="0.004495" iyz="9E-06" izz="0.002079"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="package://kortex_description/arms/gen3/7dof/meshes/SphericalWrist2_Link.STL"/></geometry>
      <material name=""><color rgba="0.75294 0.75294 0.75294 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <geometry><mesh filename="package://kortex_description/meshes/CUBE_ASCII.STL" scale="0.09 0.09 0.1"/></geometry>
    </collision>
  </link>
  <link name="Bracelet_Link">
    <inertial>
      <origin xyz="-0.000648 -0.000166 0.084487" rpy="0 0 0"/>
      <mass value="1.697"/>
      <inertia ixx="0.004622" ixy="9E-06" ixz="6E-05" iyy="0.004495" iyz="9E-06" izz="0.002079"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="package://kortex_description/arms/gen3/7dof/meshes/Bracelet_Link.STL"/></geometry>
      <material name=""><color rgba="0.75294 0.75294 0.75294 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <geometry><mesh filename="package://kortex_description/meshes/CUBE_ASCII.STL" scale="0.09 0.09 0.1"/></geometry>
    </collision>
  </link>
  <joint name="Actuator1" type="continuous">
    <origin xyz="0 0 0.15643" rpy="3.1416 2.7629E-18 -4.9305E-36"/>
    <parent link="base_link"/>
    <child link="Shoulder_Link"/>
    <axis xyz="0 0 1"/>
    <limit effort="39" velocity="1.3963"/>
  </joint>
  <joint name="Actuator2" type="revolute">
    <origin xyz="0 0.005375 -0.12838" rpy="1.5708 2.1343E-17 -1.1102E-16"/>
    <parent link="Shoulder_Link"/>
    <child link="HalfArm1_Link"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.41" upper="2.41" effort="39" velocity="1.3963"/>
  </joint>
  <joint name="Actuator3" type="continuous">
    <origin xyz="0 -0.21038 -0.006375" rpy="-1.5708 1.2326E-32 -2.9122E-16"/>
    <parent link="HalfArm1_Link"/>
    <child link="HalfArm2_Link"/>
    <axis xyz="0 0 1"/>
    <limit effort="39" velocity="1.3963"/>
  </joint>
  <joint name="Actuator4" type="revolute">
    <origin xyz="0 0.006375 -0.21038" rpy="1.5708 -6.6954E-17 -1.6653E-16"/>
    <parent link="HalfArm2_Link"/>
    <child link="ForeArm_Link"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.66" upper="2.66" effort="39" velocity="1.3963"/>
  </joint>
  <joint name="Actuator5" type="continuous">
    <origin xyz="0 -0.20843 -0.006375" rpy="-1.5708 2.2204E-16 -6.1629E-33"/>
    <parent link="ForeArm_Link"/>
    <child link="SphericalWrist1_Link"/>
    <axis xyz="0 0 1"/>
    <limit effort="39" velocity="1.3963"/>
  </joint>
  <joint name="Actuator6" type="revolute">
    <origin xyz="0 0.00017505 -0.10593" rpy="1.5708 9.2076E-28 -8.2157E-15"/>
    <parent link="SphericalWrist1_Link"/>
    <child link="SphericalWrist2_Link"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.23" upper="2.23" effort="39" velocity="1.3963"/>
  </joint>
  <joint name="Actuator7" type="continuous">
    <origin xyz="0 -0.10593 -0.00017505" rpy="-1.5708 -5.5511E-17 9.6396E-17"/>
    <parent link="SphericalWrist2_Link"/>
    <child link="Bracelet_Link"/>
    <axis xyz="0 0 1"/>
    <limit effort="39" velocity="1.3963"/>
  </joint>
  <link name="EndEffector_Link"/>
  <joint name="EndEffector" type="fixed">
    <origin xyz="0 0 -0.0615250000000001" rpy="3.14159265358979 1.09937075168372E-32 0"/>
    <parent link="Bracelet_Link"/>
    <child link="EndEffector_Link"/>
    <axis xyz="0 0 0"/>
  </joint>
  <link name="robotiq_arg2f_base_link">
    <collision>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.06"/></geometry>
    </collision>
  </link>
  <joint name="robotiq_arg2f_base_joint" type="fixed">
    <parent link="EndEffector_Link"/>
    <child link="robotiq_arg2f_base_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="left_outer_knuckle">
    <collision>
      <geometry><mesh filename="package://robotiq_description/meshes/cube.stl" scale="0.01 0.02 0.04"/></geometry>
    </collision>
  </link>
  <joint name="finger_joint" type="revolute">
    <origin xyz="0 -0.0306011 0.054904" rpy="0 0 3.141592653589793"/>
    <parent link="robotiq_arg2f_base_link"/>
    <child link="left_outer_knuckle"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.8" velocity="2.0" effort="1000"/>
  </joint>
  <link name="left_inner_knuckle">
    <collision>
      <geometry><mesh filename="package://robotiq_description/meshes/cube.stl" scale="0.01 0.02 0.04"/></geometry>
    </collision>
  </link>
  <joint name="left_inner_knuckle_joint" type="revolute">
    <origin xyz="0 -0.0127 0.06142" rpy="0 0 3.141592653589793"/>
    <parent link="robotiq_arg2f_base_link"/>
    <child link="left_inner_knuckle"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.8" velocity="2.0" effort="1000"/>
    <mimic joint="finger_joint" multiplier="1" offset="0"/>
  </joint>
  <link name="left_inner_finger">
    <collision>
      <geometry><mesh filename="package://robotiq_description/meshes/cube.stl" scale="0.01 0.02 0.04"/></geometry>
    </collision>
  </link>
  <joint name="left_inner_finger_joint" type="revolute">
    <origin xyz="0 0.0376 0.043" rpy="0 0 0"/>
    <parent link="left_outer_knuckle"/>
    <child link="left_inner_finger"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.8" velocity="2.0" effort="1000"/>
    <mimic joint="finger_joint" multiplier="-1" offset="0"/>
  </joint>
  <link name="right_outer_knuckle">
    <collision>
      <geometry><mesh filename="package://robotiq_description/meshes/cube.stl" scale="0.01 0.02 0.04"/></geometry>
    </collision>
  </link>
  <joint name="right_outer_knuckle_joint" type="revolute">
    <origin xyz="0 0.0306011 0.054904" rpy="0 0 0"/>
    <parent link="robotiq_arg2f_base_link"/>
    <child link="right_outer_knuckle"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.8" velocity="2.0" effort="1000"/>
    <mimic joint="finger_joint" multiplier="1" offset="0.1"/>
  </joint>
  <link name="right_inner_finger">
    <collision>
      <geometry><mesh filename="package://robotiq_description/meshes/cube.stl" scale="0.01 0.02 0.04"/></geometry>
    </collision>
  </link>
  <joint name="right_inner_finger_joint" type="revolute">
    <origin xyz="0 0.0376 0.043" rpy="0 0 0"/>
    <parent link="right_outer_knuckle"/>
    <child link="right_inner_finger"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.8" velocity="2.0" effort="1000"/>
    <mimic joint="right_outer_knuckle_joint" multiplier="-1" offset="0"/>
  </joint>
  <transmission name="finger_joint_trans">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="finger_joint"><hardwareInterface>hardware_interface/PositionJointInterface</hardwareInterface></joint>
    <actuator name="finger_joint_motor"><mechanicalReduction>1</mechanicalReduction></actuator>
  </transmission>
</robot>
