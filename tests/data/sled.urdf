<?xml version="1.0"?>
<!-- Test body for mtac slope tests: a 10 kg sled on four sphere feet, no revolute joints. -->
<robot name="sled">
  <link name="body">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="10"/>
      <inertia ixx="0.1" iyy="0.15" izz="0.2" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="body_to_FL" type="fixed">
    <parent link="body"/>
    <child link="FL_FOOT"/>
    <origin xyz="0.2 0.15 -0.1" rpy="0 0 0"/>
  </joint>
  <link name="FL_FOOT">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="1e-5" iyy="1e-5" izz="1e-5" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.03"/></geometry>
    </collision>
  </link>
  <joint name="body_to_FR" type="fixed">
    <parent link="body"/>
    <child link="FR_FOOT"/>
    <origin xyz="0.2 -0.15 -0.1" rpy="0 0 0"/>
  </joint>
  <link name="FR_FOOT">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="1e-5" iyy="1e-5" izz="1e-5" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.03"/></geometry>
    </collision>
  </link>
  <joint name="body_to_HL" type="fixed">
    <parent link="body"/>
    <child link="HL_FOOT"/>
    <origin xyz="-0.2 0.15 -0.1" rpy="0 0 0"/>
  </joint>
  <link name="HL_FOOT">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="1e-5" iyy="1e-5" izz="1e-5" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.03"/></geometry>
    </collision>
  </link>
  <joint name="body_to_HR" type="fixed">
    <parent link="body"/>
    <child link="HR_FOOT"/>
    <origin xyz="-0.2 -0.15 -0.1" rpy="0 0 0"/>
  </joint>
  <link name="HR_FOOT">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="1e-5" iyy="1e-5" izz="1e-5" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.03"/></geometry>
    </collision>
  </link>
</robot>
