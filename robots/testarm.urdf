<?xml version="1.0"?>
<!-- dyngen's test arm: what the real robots lack. Unaligned and unnormalised axes, a continuous
     and two prismatic joints, a fixed joint in the middle of the chain, a massive link hanging off
     it, inertial frames with rpy, products of inertia, a movable side branch (welded when the
     chain ends at tip = "link5"), and joint friction. Checked against Pinocchio. -->
<robot name="testarm">
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <mass value="3.0"/>
      <inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.03"/>
    </inertial>
  </link>
  <joint name="j1" type="revolute">
    <parent link="base_link"/>
    <child link="link1"/>
    <origin xyz="0 0 0.3" rpy="0 0 0.2"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.5" upper="2.5" effort="100" velocity="2"/>
    <dynamics damping="0.5" friction="0.1"/>
  </joint>
  <link name="link1">
    <inertial>
      <origin xyz="0.02 -0.01 0.12" rpy="0.3 -0.2 0.1"/>
      <mass value="2.2"/>
      <inertia ixx="0.031" ixy="0.002" ixz="-0.0015" iyy="0.027" iyz="0.001" izz="0.012"/>
    </inertial>
  </link>
  <joint name="j2" type="continuous">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0.1 0.05 0.2" rpy="0.5 0.1 -0.3"/>
    <axis xyz="0.3 0.5 0.81"/>
    <dynamics damping="0.2"/>
  </joint>
  <link name="link2">
    <inertial>
      <origin xyz="0.15 0.01 -0.02" rpy="-0.4 0.2 0.7"/>
      <mass value="1.7"/>
      <inertia ixx="0.004" ixy="-0.0007" ixz="0.0004" iyy="0.019" iyz="0.0003" izz="0.018"/>
    </inertial>
  </link>
  <joint name="j2_extension" type="fixed">
    <parent link="link2"/>
    <child link="link2b"/>
    <origin xyz="0.25 0 0" rpy="0 0.4 0"/>
  </joint>
  <link name="link2b">
    <inertial>
      <origin xyz="0.05 0 0.01" rpy="0 0 0.3"/>
      <mass value="0.6"/>
      <inertia ixx="0.0009" ixy="0.0001" ixz="0" iyy="0.0011" iyz="-0.0001" izz="0.0012"/>
    </inertial>
  </link>
  <joint name="j3" type="prismatic">
    <parent link="link2b"/>
    <child link="link3"/>
    <origin xyz="0.05 0 0.1" rpy="-0.2 0.3 0.1"/>
    <axis xyz="1 0.2 -0.1"/>
    <limit lower="0" upper="0.5" effort="200" velocity="0.5"/>
    <dynamics damping="3.0" friction="1.5"/>
  </joint>
  <link name="link3">
    <inertial>
      <origin xyz="0.1 0.02 0" rpy="0 0.1 0"/>
      <mass value="1.1"/>
      <inertia ixx="0.002" ixy="0" ixz="0.0002" iyy="0.006" iyz="0" izz="0.0065"/>
    </inertial>
  </link>
  <joint name="sensor_mount" type="fixed">
    <parent link="link3"/>
    <child link="sensor"/>
    <origin xyz="0 0.06 0.03" rpy="0.2 0 0"/>
  </joint>
  <link name="sensor">
    <inertial>
      <origin xyz="0 0 0.01" rpy="0 0 0"/>
      <mass value="0.25"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.00015"/>
    </inertial>
  </link>
  <joint name="j4" type="revolute">
    <parent link="link3"/>
    <child link="link4"/>
    <origin xyz="0.2 0.1 0.02" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" effort="50" velocity="3"/>
  </joint>
  <link name="link4">
    <inertial>
      <origin xyz="0 0.05 0.03" rpy="0.1 0.2 0.3"/>
      <mass value="0.8"/>
      <inertia ixx="0.0012" ixy="0.0001" ixz="0.0002" iyy="0.0009" iyz="-0.0001" izz="0.0014"/>
    </inertial>
  </link>
  <joint name="side_finger" type="revolute">
    <parent link="link4"/>
    <child link="finger"/>
    <origin xyz="0.03 0.08 0" rpy="0 0 0.5"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.5" upper="0.5" effort="5" velocity="1"/>
  </joint>
  <link name="finger">
    <inertial>
      <origin xyz="0.02 0 0" rpy="0 0 0"/>
      <mass value="0.12"/>
      <inertia ixx="0.00001" ixy="0" ixz="0" iyy="0.00003" iyz="0" izz="0.00003"/>
    </inertial>
  </link>
  <joint name="j5" type="prismatic">
    <parent link="link4"/>
    <child link="link5"/>
    <origin xyz="0 0.12 0" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-0.1" upper="0.2" effort="30" velocity="0.3"/>
  </joint>
  <link name="link5">
    <inertial>
      <origin xyz="0.01 0 -0.04" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.0004" ixy="0" ixz="0.00005" iyy="0.0005" iyz="0" izz="0.0002"/>
    </inertial>
  </link>
</robot>
