<?xml version="1.0"?>
<!-- Written for ompl_mgs's loader tests, in the form Clearpath's bases ship (Ridgeback, Jackal, Husky): an
     empty base_link, a chassis on a fixed joint with a zero axis, mecanum wheels as continuous joints with
     neither limits nor dynamics and an axis carrying an rpy attribute, sensor frames without geometry,
     Gazebo plugins, a top plate mesh through a file:// URI. A planar joint from odom moves the base, as
     users add for mobile manipulation. -->
<robot name="ridgeback" xmlns:xacro="http://ros.org/wiki/xacro">
  <link name="odom"/>
  <joint name="base_planar" type="planar">
    <parent link="odom"/>
    <child link="base_link"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="base_link">
  </link>
  <joint name="base_link_joint" type="fixed">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="base_link"/>
    <child link="chassis_link"/>
    <axis xyz="0 0 0"/>
  </joint>
  <link name="chassis_link">
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 1.5707963267948966"/>
      <geometry>
        <mesh filename="package://ridgeback_description/meshes/body.stl"/>
      </geometry>
      <material name="dark_grey"><color rgba="0.2 0.2 0.2 1.0"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0.061875" rpy="0 0 0"/>
      <geometry>
        <box size="0.96 0.793 0.12375"/>
      </geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.29" rpy="0 0 0"/>
      <geometry>
        <mesh filename="file://@CORPUS_DIR@/meshes/cube.stl" scale="0.79 0.64 0.012"/>
      </geometry>
    </collision>
    <inertial>
      <origin xyz="0.012 0.002 0.067" rpy="0 0 0"/>
      <mass value="165.304"/>
      <inertia ixx="4.4744" ixy="0.03098" ixz="0.003647" iyy="7.1624" iyz="0.1228" izz="4.6155"/>
    </inertial>
  </link>
  <link name="front_left_wheel_link">
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry>
        <cylinder length="0.0759" radius="0.0759"/>
      </geometry>
    </collision>
  </link>
  <joint name="front_left_wheel" type="continuous">
    <parent link="chassis_link"/>
    <child link="front_left_wheel_link"/>
    <origin xyz="0.319 0.2755 0.0759" rpy="0 0 0"/>
    <axis xyz="0 1 0" rpy="0 0 0"/>
  </joint>
  <link name="rear_right_wheel_link">
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry>
        <cylinder length="0.0759" radius="0.0759"/>
      </geometry>
    </collision>
  </link>
  <joint name="rear_right_wheel" type="continuous">
    <parent link="chassis_link"/>
    <child link="rear_right_wheel_link"/>
    <origin xyz="-0.319 -0.2755 0.0759" rpy="0 0 0"/>
    <axis xyz="0 1 0" rpy="0 0 0"/>
  </joint>
  <link name="imu_link"/>
  <joint name="imu_joint" type="fixed">
    <origin xyz="0.2085 -0.2902 0.1681" rpy="3.141592653589793 0 -1.5707963267948966"/>
    <parent link="chassis_link"/>
    <child link="imu_link"/>
  </joint>
  <link name="mid_mount"/>
  <joint name="mid_mount_joint" type="fixed">
    <parent link="chassis_link"/>
    <child link="mid_mount"/>
    <origin xyz="0 0 0.27774" rpy="0 0 0"/>
  </joint>
  <gazebo>
    <plugin name="ridgeback_ros_force_based_move" filename="libridgeback_ros_force_based_move.so">
      <robotNamespace>/</robotNamespace>
      <commandTopic>cmd_vel</commandTopic>
      <odometryRate>25.0</odometryRate>
      <cmdVelTimeOut>0.25</cmdVelTimeOut>
      <publishOdometryTf>0</publishOdometryTf>
    </plugin>
  </gazebo>
  <gazebo reference="imu_link">
    <sensor name="imu_sensor" type="imu">
      <always_on>true</always_on>
      <update_rate>50</update_rate>
    </sensor>
  </gazebo>
</robot>
