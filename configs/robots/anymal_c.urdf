<?xml version="1.0"?>
<!-- ANYmal C for mtac, written by configs/robots/make_anymal_c_urdf.py from
     previous_work_facts.md section 6 (legged_gym anymal_c URDF). Meshes omitted. -->
<robot name="anymal_c">
  <link name="base">
    <inertial>
      <origin xyz="-0.0257604082 -0.00026064494 0.0124867143" rpy="0 0 0"/>
      <mass value="18.21317"/>
      <inertia ixx="0.123695315" iyy="1.31535216" izz="1.2770351" ixy="0.00930146848" ixz="0.0570625186" iyz="-0.000182925613"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 1.57079633 0"/>
      <geometry><cylinder radius="0.1" length="0.75"/></geometry>
    </collision>
  </link>
  <joint name="base_to_LF_HAA_drive" type="fixed">
    <parent link="base"/>
    <child link="LF_HAA_drive"/>
    <origin xyz="0.2999 0.104 0" rpy="2.61799 0 0"/>
  </joint>
  <link name="LF_HAA_drive">
    <inertial>
      <origin xyz="-0.063 7e-05 0.00046" rpy="0 0 0"/>
      <mass value="2.04"/>
      <inertia ixx="0.001053013" iyy="0.001805509" izz="0.001765827" ixy="4.527e-05" ixz="8.855e-05" iyz="9.909e-05"/>
    </inertial>
  </link>
  <joint name="LF_HAA" type="revolute">
    <parent link="LF_HAA_drive"/>
    <child link="LF_HIP"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit effort="80" velocity="20"/>
    <dynamics damping="0" friction="0"/>
  </joint>
  <link name="LF_HIP">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.001"/>
      <inertia ixx="1e-06" iyy="1e-06" izz="1e-06" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="LF_HIP_to_hip_fixed" type="fixed">
    <parent link="LF_HIP"/>
    <child link="LF_hip_fixed"/>
    <origin xyz="0 0 0" rpy="-2.61799 0 0"/>
  </joint>
  <link name="LF_hip_fixed">
    <inertial>
      <origin xyz="0.048 0.008 -0.003" rpy="0 0 0"/>
      <mass value="0.74"/>
      <inertia ixx="0.001393106" iyy="0.003798579" izz="0.003897509" ixy="8.4012e-05" ixz="2.3378e-05" iyz="7.1319e-05"/>
    </inertial>
  </link>
  <joint name="LF_hip_fixed_to_HFE_drive" type="fixed">
    <parent link="LF_hip_fixed"/>
    <child link="LF_HFE_drive"/>
    <origin xyz="0.0599 0.08381 0" rpy="0 0 1.57079633"/>
  </joint>
  <link name="LF_HFE_drive">
    <inertial>
      <origin xyz="-0.063 7e-05 0.00046" rpy="0 0 0"/>
      <mass value="2.04"/>
      <inertia ixx="0.001053013" iyy="0.001805509" izz="0.001765827" ixy="4.527e-05" ixz="8.855e-05" iyz="9.909e-05"/>
    </inertial>
  </link>
  <joint name="LF_HFE" type="revolute">
    <parent link="LF_HFE_drive"/>
    <child link="LF_THIGH"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit effort="80" velocity="20"/>
    <dynamics damping="0" friction="0"/>
  </joint>
  <link name="LF_THIGH">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.001"/>
      <inertia ixx="1e-06" iyy="1e-06" izz="1e-06" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="LF_THIGH_to_thigh_fixed" type="fixed">
    <parent link="LF_THIGH"/>
    <child link="LF_thigh_fixed"/>
    <origin xyz="0 0 0" rpy="0 0 -1.57079633"/>
  </joint>
  <link name="LF_thigh_fixed">
    <inertial>
      <origin xyz="0 0.018 -0.169" rpy="0 0 0"/>
      <mass value="1.03"/>
      <inertia ixx="0.018644469" iyy="0.019312599" izz="0.002838361" ixy="5.2e-08" ixz="1.0157e-05" iyz="0.002520077"/>
    </inertial>
  </link>
  <joint name="LF_thigh_fixed_to_KFE_drive" type="fixed">
    <parent link="LF_thigh_fixed"/>
    <child link="LF_KFE_drive"/>
    <origin xyz="0 0.1003 -0.285" rpy="0 0 1.57079633"/>
  </joint>
  <link name="LF_KFE_drive">
    <inertial>
      <origin xyz="-0.063 7e-05 0.00046" rpy="0 0 0"/>
      <mass value="2.04"/>
      <inertia ixx="0.001053013" iyy="0.001805509" izz="0.001765827" ixy="4.527e-05" ixz="8.855e-05" iyz="9.909e-05"/>
    </inertial>
    <collision>
      <origin xyz="-0.07 0 0" rpy="0 1.57079633 0"/>
      <geometry><cylinder radius="0.06" length="0.08"/></geometry>
    </collision>
  </link>
  <joint name="LF_KFE" type="revolute">
    <parent link="LF_KFE_drive"/>
    <child link="LF_SHANK"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit effort="80" velocity="20"/>
    <dynamics damping="0" friction="0"/>
  </joint>
  <link name="LF_SHANK">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.001"/>
      <inertia ixx="1e-06" iyy="1e-06" izz="1e-06" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <collision>
      <origin xyz="0.01 -0.1 -0.2" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0175" length="0.2"/></geometry>
    </collision>
  </link>
  <joint name="LF_SHANK_to_shank_fixed" type="fixed">
    <parent link="LF_SHANK"/>
    <child link="LF_shank_fixed"/>
    <origin xyz="0 0 0" rpy="0 0 -1.57079633"/>
  </joint>
  <link name="LF_shank_fixed">
    <inertial>
      <origin xyz="0.03463 0.00688 0.00098" rpy="0 0 0"/>
      <mass value="0.33742"/>
      <inertia ixx="0.00032748005" iyy="0.00110974122" izz="0.00089388521" ixy="2.142561e-05" ixz="1.33942e-05" iyz="7.601e-08"/>
    </inertial>
  </link>
  <joint name="LF_shank_fixed_to_FOOT" type="fixed">
    <parent link="LF_shank_fixed"/>
    <child link="LF_FOOT"/>
    <origin xyz="0.08795 0.01305 -0.33797" rpy="0 0 0"/>
  </joint>
  <link name="LF_FOOT">
    <inertial>
      <origin xyz="0.00948 -0.00948 0.1468" rpy="0 0 0"/>
      <mass value="0.25"/>
      <inertia ixx="0.00317174097" iyy="0.00317174092" izz="8.319196e-05" ixy="2.63048e-06" ixz="6.815581e-05" iyz="6.815583e-05"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.0225" rpy="0 0 0"/>
      <geometry><sphere radius="0.03"/></geometry>
    </collision>
  </link>
  <joint name="base_to_LH_HAA_drive" type="fixed">
    <parent link="base"/>
    <child link="LH_HAA_drive"/>
    <origin xyz="-0.2999 0.104 0" rpy="-2.61799 0 -3.14159265"/>
  </joint>
  <link name="LH_HAA_drive">
    <inertial>
      <origin xyz="-0.063 7e-05 0.00046" rpy="0 0 0"/>
      <mass value="2.04"/>
      <inertia ixx="0.001053013" iyy="0.001805509" izz="0.001765827" ixy="4.527e-05" ixz="8.855e-05" iyz="9.909e-05"/>
    </inertial>
  </link>
  <joint name="LH_HAA" type="revolute">
    <parent link="LH_HAA_drive"/>
    <child link="LH_HIP"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit effort="80" velocity="20"/>
    <dynamics damping="0" friction="0"/>
  </joint>
  <link name="LH_HIP">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.001"/>
      <inertia ixx="1e-06" iyy="1e-06" izz="1e-06" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="LH_HIP_to_hip_fixed" type="fixed">
    <parent link="LH_HIP"/>
    <child link="LH_hip_fixed"/>
    <origin xyz="0 0 0" rpy="-2.61799 0 -3.14159265"/>
  </joint>
  <link name="LH_hip_fixed">
    <inertial>
      <origin xyz="-0.048 0.008 -0.003" rpy="0 0 0"/>
      <mass value="0.74"/>
      <inertia ixx="0.001393106" iyy="0.003798579" izz="0.003897509" ixy="-8.4012e-05" ixz="-2.3378e-05" iyz="7.1319e-05"/>
    </inertial>
  </link>
  <joint name="LH_hip_fixed_to_HFE_drive" type="fixed">
    <parent link="LH_hip_fixed"/>
    <child link="LH_HFE_drive"/>
    <origin xyz="-0.0599 0.08381 0" rpy="0 0 1.57079633"/>
  </joint>
  <link name="LH_HFE_drive">
    <inertial>
      <origin xyz="-0.063 7e-05 0.00046" rpy="0 0 0"/>
      <mass value="2.04"/>
      <inertia ixx="0.001053013" iyy="0.001805509" izz="0.001765827" ixy="4.527e-05" ixz="8.855e-05" iyz="9.909e-05"/>
    </inertial>
  </link>
  <joint name="LH_HFE" type="revolute">
    <parent link="LH_HFE_drive"/>
    <child link="LH_THIGH"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit effort="80" velocity="20"/>
    <dynamics damping="0" friction="0"/>
  </joint>
  <link name="LH_THIGH">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.001"/>
      <inertia ixx="1e-06" iyy="1e-06" izz="1e-06" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="LH_THIGH_to_thigh_fixed" type="fixed">
    <parent link="LH_THIGH"/>
    <child link="LH_thigh_fixed"/>
    <origin xyz="0 0 0" rpy="0 0 -1.57079633"/>
  </joint>
  <link name="LH_thigh_fixed">
    <inertial>
      <origin xyz="0 0.018 -0.169" rpy="0 0 0"/>
      <mass value="1.03"/>
      <inertia ixx="0.018644469" iyy="0.019312599" izz="0.002838361" ixy="-5.2e-08" ixz="-1.0157e-05" iyz="0.002520077"/>
    </inertial>
  </link>
  <joint name="LH_thigh_fixed_to_KFE_drive" type="fixed">
    <parent link="LH_thigh_fixed"/>
    <child link="LH_KFE_drive"/>
    <origin xyz="0 0.1003 -0.285" rpy="0 0 1.57079633"/>
  </joint>
  <link name="LH_KFE_drive">
    <inertial>
      <origin xyz="-0.063 7e-05 0.00046" rpy="0 0 0"/>
      <mass value="2.04"/>
      <inertia ixx="0.001053013" iyy="0.001805509" izz="0.001765827" ixy="4.527e-05" ixz="8.855e-05" iyz="9.909e-05"/>
    </inertial>
    <collision>
      <origin xyz="-0.07 0 0" rpy="0 1.57079633 0"/>
      <geometry><cylinder radius="0.06" length="0.08"/></geometry>
    </collision>
  </link>
  <joint name="LH_KFE" type="revolute">
    <parent link="LH_KFE_drive"/>
    <child link="LH_SHANK"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit effort="80" velocity="20"/>
    <dynamics damping="0" friction="0"/>
  </joint>
  <link name="LH_SHANK">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.001"/>
      <inertia ixx="1e-06" iyy="1e-06" izz="1e-06" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <collision>
      <origin xyz="0.01 0.1 -0.2" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0175" length="0.2"/></geometry>
    </collision>
  </link>
  <joint name="LH_SHANK_to_shank_fixed" type="fixed">
    <parent link="LH_SHANK"/>
    <child link="LH_shank_fixed"/>
    <origin xyz="0 0 0" rpy="0 0 -1.57079633"/>
  </joint>
  <link name="LH_shank_fixed">
    <inertial>
      <origin xyz="-0.03463 0.00688 0.00098" rpy="0 0 0"/>
      <mass value="0.33742"/>
      <inertia ixx="0.00032748005" iyy="0.00110974122" izz="0.00089388521" ixy="-2.142561e-05" ixz="-1.33942e-05" iyz="7.601e-08"/>
    </inertial>
  </link>
  <joint name="LH_shank_fixed_to_FOOT" type="fixed">
    <parent link="LH_shank_fixed"/>
    <child link="LH_FOOT"/>
    <origin xyz="-0.08795 0.01305 -0.33797" rpy="0 0 0"/>
  </joint>
  <link name="LH_FOOT">
    <inertial>
      <origin xyz="-0.00948 -0.00948 0.1468" rpy="0 0 0"/>
      <mass value="0.25"/>
      <inertia ixx="0.00317174097" iyy="0.00317174092" izz="8.319196e-05" ixy="-2.63048e-06" ixz="-6.815581e-05" iyz="6.815583e-05"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.0225" rpy="0 0 0"/>
      <geometry><sphere radius="0.03"/></geometry>
    </collision>
  </link>
  <joint name="base_to_RF_HAA_drive" type="fixed">
    <parent link="base"/>
    <child link="RF_HAA_drive"/>
    <origin xyz="0.2999 -0.104 0" rpy="-2.61799 0 0"/>
  </joint>
  <link name="RF_HAA_drive">
    <inertial>
      <origin xyz="-0.063 7e-05 0.00046" rpy="0 0 0"/>
      <mass value="2.04"/>
      <inertia ixx="0.001053013" iyy="0.001805509" izz="0.001765827" ixy="4.527e-05" ixz="8.855e-05" iyz="9.909e-05"/>
    </inertial>
  </link>
  <joint name="RF_HAA" type="revolute">
    <parent link="RF_HAA_drive"/>
    <child link="RF_HIP"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit effort="80" velocity="20"/>
    <dynamics damping="0" friction="0"/>
  </joint>
  <link name="RF_HIP">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.001"/>
      <inertia ixx="1e-06" iyy="1e-06" izz="1e-06" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="RF_HIP_to_hip_fixed" type="fixed">
    <parent link="RF_HIP"/>
    <child link="RF_hip_fixed"/>
    <origin xyz="0 0 0" rpy="2.61799 0 0"/>
  </joint>
  <link name="RF_hip_fixed">
    <inertial>
      <origin xyz="0.048 -0.008 -0.003" rpy="0 0 0"/>
      <mass value="0.74"/>
      <inertia ixx="0.001393106" iyy="0.003798579" izz="0.003897509" ixy="-8.4012e-05" ixz="2.3378e-05" iyz="-7.1319e-05"/>
    </inertial>
  </link>
  <joint name="RF_hip_fixed_to_HFE_drive" type="fixed">
    <parent link="RF_hip_fixed"/>
    <child link="RF_HFE_drive"/>
    <origin xyz="0.0599 -0.08381 0" rpy="0 0 -1.57079633"/>
  </joint>
  <link name="RF_HFE_drive">
    <inertial>
      <origin xyz="-0.063 7e-05 0.00046" rpy="0 0 0"/>
      <mass value="2.04"/>
      <inertia ixx="0.001053013" iyy="0.001805509" izz="0.001765827" ixy="4.527e-05" ixz="8.855e-05" iyz="9.909e-05"/>
    </inertial>
  </link>
  <joint name="RF_HFE" type="revolute">
    <parent link="RF_HFE_drive"/>
    <child link="RF_THIGH"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit effort="80" velocity="20"/>
    <dynamics damping="0" friction="0"/>
  </joint>
  <link name="RF_THIGH">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.001"/>
      <inertia ixx="1e-06" iyy="1e-06" izz="1e-06" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="RF_THIGH_to_thigh_fixed" type="fixed">
    <parent link="RF_THIGH"/>
    <child link="RF_thigh_fixed"/>
    <origin xyz="0 0 0" rpy="0 0 1.57079633"/>
  </joint>
  <link name="RF_thigh_fixed">
    <inertial>
      <origin xyz="0 -0.018 -0.169" rpy="0 0 0"/>
      <mass value="1.03"/>
      <inertia ixx="0.018644469" iyy="0.019312599" izz="0.002838361" ixy="-5.2e-08" ixz="1.0157e-05" iyz="-0.002520077"/>
    </inertial>
  </link>
  <joint name="RF_thigh_fixed_to_KFE_drive" type="fixed">
    <parent link="RF_thigh_fixed"/>
    <child link="RF_KFE_drive"/>
    <origin xyz="0 -0.1003 -0.285" rpy="0 0 -1.57079633"/>
  </joint>
  <link name="RF_KFE_drive">
    <inertial>
      <origin xyz="-0.063 7e-05 0.00046" rpy="0 0 0"/>
      <mass value="2.04"/>
      <inertia ixx="0.001053013" iyy="0.001805509" izz="0.001765827" ixy="4.527e-05" ixz="8.855e-05" iyz="9.909e-05"/>
    </inertial>
    <collision>
      <origin xyz="-0.07 0 0" rpy="0 1.57079633 0"/>
      <geometry><cylinder radius="0.06" length="0.08"/></geometry>
    </collision>
  </link>
  <joint name="RF_KFE" type="revolute">
    <parent link="RF_KFE_drive"/>
    <child link="RF_SHANK"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit effort="80" velocity="20"/>
    <dynamics damping="0" friction="0"/>
  </joint>
  <link name="RF_SHANK">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.001"/>
      <inertia ixx="1e-06" iyy="1e-06" izz="1e-06" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <collision>
      <origin xyz="0.01 0.1 -0.2" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0175" length="0.2"/></geometry>
    </collision>
  </link>
  <joint name="RF_SHANK_to_shank_fixed" type="fixed">
    <parent link="RF_SHANK"/>
    <child link="RF_shank_fixed"/>
    <origin xyz="0 0 0" rpy="0 0 1.57079633"/>
  </joint>
  <link name="RF_shank_fixed">
    <inertial>
      <origin xyz="0.03463 -0.00688 0.00098" rpy="0 0 0"/>
      <mass value="0.33742"/>
      <inertia ixx="0.00032748005" iyy="0.00110974122" izz="0.00089388521" ixy="-2.142561e-05" ixz="1.33942e-05" iyz="-7.601e-08"/>
    </inertial>
  </link>
  <joint name="RF_shank_fixed_to_FOOT" type="fixed">
    <parent link="RF_shank_fixed"/>
    <child link="RF_FOOT"/>
    <origin xyz="0.08795 -0.01305 -0.33797" rpy="0 0 0"/>
  </joint>
  <link name="RF_FOOT">
    <inertial>
      <origin xyz="0.00948 0.00948 0.1468" rpy="0 0 0"/>
      <mass value="0.25"/>
      <inertia ixx="0.00317174097" iyy="0.00317174092" izz="8.319196e-05" ixy="-2.63048e-06" ixz="6.815581e-05" iyz="-6.815583e-05"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.0225" rpy="0 0 0"/>
      <geometry><sphere radius="0.03"/></geometry>
    </collision>
  </link>
  <joint name="base_to_RH_HAA_drive" type="fixed">
    <parent link="base"/>
    <child link="RH_HAA_drive"/>
    <origin xyz="-0.2999 -0.104 0" rpy="2.61799 0 -3.14159265"/>
  </joint>
  <link name="RH_HAA_drive">
    <inertial>
      <origin xyz="-0.063 7e-05 0.00046" rpy="0 0 0"/>
      <mass value="2.04"/>
      <inertia ixx="0.001053013" iyy="0.001805509" izz="0.001765827" ixy="4.527e-05" ixz="8.855e-05" iyz="9.909e-05"/>
    </inertial>
  </link>
  <joint name="RH_HAA" type="revolute">
    <parent link="RH_HAA_drive"/>
    <child link="RH_HIP"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit effort="80" velocity="20"/>
    <dynamics damping="0" friction="0"/>
  </joint>
  <link name="RH_HIP">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.001"/>
      <inertia ixx="1e-06" iyy="1e-06" izz="1e-06" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="RH_HIP_to_hip_fixed" type="fixed">
    <parent link="RH_HIP"/>
    <child link="RH_hip_fixed"/>
    <origin xyz="0 0 0" rpy="2.61799 0 -3.14159265"/>
  </joint>
  <link name="RH_hip_fixed">
    <inertial>
      <origin xyz="-0.048 -0.008 -0.003" rpy="0 0 0"/>
      <mass value="0.74"/>
      <inertia ixx="0.001393106" iyy="0.003798579" izz="0.003897509" ixy="8.4012e-05" ixz="-2.3378e-05" iyz="-7.1319e-05"/>
    </inertial>
  </link>
  <joint name="RH_hip_fixed_to_HFE_drive" type="fixed">
    <parent link="RH_hip_fixed"/>
    <child link="RH_HFE_drive"/>
    <origin xyz="-0.0599 -0.08381 0" rpy="0 0 -1.57079633"/>
  </joint>
  <link name="RH_HFE_drive">
    <inertial>
      <origin xyz="-0.063 7e-05 0.00046" rpy="0 0 0"/>
      <mass value="2.04"/>
      <inertia ixx="0.001053013" iyy="0.001805509" izz="0.001765827" ixy="4.527e-05" ixz="8.855e-05" iyz="9.909e-05"/>
    </inertial>
  </link>
  <joint name="RH_HFE" type="revolute">
    <parent link="RH_HFE_drive"/>
    <child link="RH_THIGH"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit effort="80" velocity="20"/>
    <dynamics damping="0" friction="0"/>
  </joint>
  <link name="RH_THIGH">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.001"/>
      <inertia ixx="1e-06" iyy="1e-06" izz="1e-06" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="RH_THIGH_to_thigh_fixed" type="fixed">
    <parent link="RH_THIGH"/>
    <child link="RH_thigh_fixed"/>
    <origin xyz="0 0 0" rpy="0 0 1.57079633"/>
  </joint>
  <link name="RH_thigh_fixed">
    <inertial>
      <origin xyz="0 -0.018 -0.169" rpy="0 0 0"/>
      <mass value="1.03"/>
      <inertia ixx="0.018644469" iyy="0.019312599" izz="0.002838361" ixy="5.2e-08" ixz="-1.0157e-05" iyz="-0.002520077"/>
    </inertial>
  </link>
  <joint name="RH_thigh_fixed_to_KFE_drive" type="fixed">
    <parent link="RH_thigh_fixed"/>
    <child link="RH_KFE_drive"/>
    <origin xyz="0 -0.1003 -0.285" rpy="0 0 -1.57079633"/>
  </joint>
  <link name="RH_KFE_drive">
    <inertial>
      <origin xyz="-0.063 7e-05 0.00046" rpy="0 0 0"/>
      <mass value="2.04"/>
      <inertia ixx="0.001053013" iyy="0.001805509" izz="0.001765827" ixy="4.527e-05" ixz="8.855e-05" iyz="9.909e-05"/>
    </inertial>
    <collision>
      <origin xyz="-0.07 0 0" rpy="0 1.57079633 0"/>
      <geometry><cylinder radius="0.06" length="0.08"/></geometry>
    </collision>
  </link>
  <joint name="RH_KFE" type="revolute">
    <parent link="RH_KFE_drive"/>
    <child link="RH_SHANK"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit effort="80" velocity="20"/>
    <dynamics damping="0" friction="0"/>
  </joint>
  <link name="RH_SHANK">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.001"/>
      <inertia ixx="1e-06" iyy="1e-06" izz="1e-06" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <collision>
      <origin xyz="0.01 -0.1 -0.2" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0175" length="0.2"/></geometry>
    </collision>
  </link>
  <joint name="RH_SHANK_to_shank_fixed" type="fixed">
    <parent link="RH_SHANK"/>
    <child link="RH_shank_fixed"/>
    <origin xyz="0 0 0" rpy="0 0 1.57079633"/>
  </joint>
  <link name="RH_shank_fixed">
    <inertial>
      <origin xyz="-0.03463 -0.00688 0.00098" rpy="0 0 0"/>
      <mass value="0.33742"/>
      <inertia ixx="0.00032748005" iyy="0.00110974122" izz="0.00089388521" ixy="2.142561e-05" ixz="-1.33942e-05" iyz="-7.601e-08"/>
    </inertial>
  </link>
  <joint name="RH_shank_fixed_to_FOOT" type="fixed">
    <parent link="RH_shank_fixed"/>
    <child link="RH_FOOT"/>
    <origin xyz="-0.08795 -0.01305 -0.33797" rpy="0 0 0"/>
  </joint>
  <link name="RH_FOOT">
    <inertial>
      <origin xyz="-0.00948 0.00948 0.1468" rpy="0 0 0"/>
      <mass value="0.25"/>
      <inertia ixx="0.00317174097" iyy="0.00317174092" izz="8.319196e-05" ixy="2.63048e-06" ixz="-6.815581e-05" iyz="-6.815583e-05"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.0225" rpy="0 0 0"/>
      <geometry><sphere radius="0.03"/></geometry>
    </collision>
  </link>
</robot>
