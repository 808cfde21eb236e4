<?xml version="1.0" ?>
<!-- Written for ompl_mgs's loader tests, in the form fetch_description ships: a differential base whose
     wheels are continuous joints (one with only effort and velocity limits, the casters with none), a
     prismatic torso with <dynamics> and <calibration>, an arm with <calibration rising>, Gazebo contact
     settings per link, links without collision (camera frames), several collision boxes on the base, and
     collision meshes with an upper-case .STL extension and a scale. -->
<robot name="fetch">
  <link name="base_link">
    <inertial>
      <origin rpy="0 0 0" xyz="-0.0036 0.0 0.0014"/>
      <mass value="70.1294"/>
      <inertia ixx="1.225" ixy="0.0099" ixz="0.0062" iyy="1.2853" iyz="-0.0034" izz="0.987"/>
    </inertial>
    <visual>
      <origin rpy="0 0 0" xyz="0 0 0"/>
      <geometry>
        <mesh filename="package://fetch_description/meshes/base_link.dae"/>
      </geometry>
    </visual>
    <collision>
      <origin rpy="0 0 0" xyz="0 0 0.18"/>
      <geometry>
        <mesh filename="package://fetch_description/meshes/CUBE_ASCII.STL" scale="0.5 0.5 0.3"/>
      </geometry>
    </collision>
    <collision>
      <origin rpy="0 0 0" xyz="0.2 0 0.05"/>
      <geometry>
        <box size="0.1 0.4 0.05"/>
      </geometry>
    </collision>
  </link>
  <gazebo reference="base_link">
    <kp>100000000.0</kp>
    <kd>10.0</kd>
    <mu1>0.1</mu1>
    <mu2>0.1</mu2>
    <fdir1>1 0 0</fdir1>
    <maxVel>10.0</maxVel>
    <minDepth>0.0005</minDepth>
    <laserRetro>0</laserRetro>
  </gazebo>
  <link name="r_wheel_link">
    <collision>
      <origin rpy="1.5707963267948966 0 0" xyz="0 0 0"/>
      <geometry>
        <cylinder length="0.0355" radius="0.0613"/>
      </geometry>
    </collision>
  </link>
  <joint name="r_wheel_joint" type="continuous">
    <origin rpy="0 0 0" xyz="0.0012914 -0.18738 0.055325"/>
    <parent link="base_link"/>
    <child link="r_wheel_link"/>
    <axis xyz="0 1 0"/>
    <limit effort="8.85" velocity="17.4"/>
  </joint>
  <link name="bellows_link"/>
  <joint name="bellows_joint" type="prismatic">
    <origin rpy="0 0 0" xyz="0 0 0"/>
    <parent link="torso_lift_link"/>
    <child link="bellows_link"/>
    <axis xyz="0 0 -1"/>
    <limit effort="5.0" lower="0" upper="0.4" velocity="0.1"/>
    <mimic joint="torso_lift_joint" multiplier="0.5" offset="0"/>
  </joint>
  <link name="fl_caster_link"/>
  <joint name="fl_caster_joint" type="continuous">
    <origin rpy="0 0 0" xyz="0.2 0.1 0.03"/>
    <parent link="base_link"/>
    <child link="fl_caster_link"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="torso_lift_link">
    <collision>
      <origin rpy="0 0 0" xyz="0 0 0.3"/>
      <geometry>
        <mesh filename="package://fetch_description/meshes/cube.stl" scale="0.2 0.3 0.6"/>
      </geometry>
    </collision>
  </link>
  <joint name="torso_lift_joint" type="prismatic">
    <origin rpy="-6.123e-17 0 0" xyz="-0.086875 0 0.37743"/>
    <parent link="base_link"/>
    <child link="torso_lift_link"/>
    <axis xyz="0 0 1"/>
    <limit effort="450.0" lower="0" upper="0.38615" velocity="0.1"/>
    <dynamics damping="100.0"/>
    <calibration rising="0.0"/>
  </joint>
  <link name="head_camera_link"/>
  <joint name="head_camera_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0.1 0 0.8"/>
    <parent link="torso_lift_link"/>
    <child link="head_camera_link"/>
  </joint>
  <link name="shoulder_pan_link">
    <collision>
      <origin rpy="0 0 0" xyz="0 0 0"/>
      <geometry>
        <mesh filename="package://fetch_description/meshes/CUBE_ASCII.STL" scale="0.15 0.15 0.1"/>
      </geometry>
    </collision>
  </link>
  <joint name="shoulder_pan_joint" type="revolute">
    <origin rpy="0 0 0" xyz="0.119525 0 0.34858"/>
    <parent link="torso_lift_link"/>
    <child link="shoulder_pan_link"/>
    <axis xyz="0 0 1"/>
    <dynamics damping="1.0"/>
    <calibration rising="0.0"/>
    <limit effort="33.82" lower="-1.6056" upper="1.6056" velocity="1.256"/>
  </joint>
  <link name="shoulder_lift_link"/>
  <joint name="shoulder_lift_joint" type="revolute">
    <origin rpy="0 0 0" xyz="0.117 0 0.0599999999999999"/>
    <parent link="shoulder_pan_link"/>
    <child link="shoulder_lift_link"/>
    <axis xyz="0 1 0"/>
    <dynamics damping="1.0"/>
    <calibration falling="0.0"/>
    <limit effort="131.76" lower="-1.221" upper="1.518" velocity="1.454"/>
  </joint>
  <link name="upperarm_roll_link"/>
  <joint name="upperarm_roll_joint" type="continuous">
    <origin rpy="0 0 0" xyz="0.219 0 0"/>
    <parent link="shoulder_lift_link"/>
    <child link="upperarm_roll_link"/>
    <axis xyz="1 0 0"/>
    <dynamics damping="5.0"/>
    <limit effort="76.94" velocity="1.571"/>
  </joint>
</robot>
