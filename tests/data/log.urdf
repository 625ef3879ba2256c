<?xml version="1.0"?>
<!-- Test body for mtac capsule tests: a 10 kg log, one capsule (URDF cylinder, radius 0.05 m,
     0.4 m between the cap centres) along its x axis, no feet, no joints. -->
<robot name="log">
  <link name="log">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="10"/>
      <inertia ixx="0.0125" iyy="0.14" izz="0.14" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 1.57079633 0"/>
      <geometry><cylinder radius="0.05" length="0.4"/></geometry>
    </collision>
  </link>
</robot>
