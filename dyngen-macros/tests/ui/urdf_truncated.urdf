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
