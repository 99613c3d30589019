<?xml version="1.0"?>
<!-- A two-finger hand written for dyngen's snapping tests (CC0, as every file made here): its
     constants are near exact the ways real files are.
     - finger a: a 7.35e-6 rad turn from a half turn (yaw 3.1415853, whose cosine is
       -0.99999999997); pi/2 to 11 digits (1.57079632679, 4.9e-12 from it); pi/2 to full
       precision beside another angle, as xacro's ${pi/2} gives (6e-17 from it).
     - finger b (URDF 1.1): the same near half turn as a quaternion; a translation written as
       1e-17; an axis with a 1e-17 component. -->
<robot name="snap_hand" version="1.1">
  <link name="palm">
    <inertial><origin xyz="0 0 0.02"/><mass value="0.4"/><inertia ixx="4e-4" ixy="0" ixz="0" iyy="4e-4" iyz="0" izz="3e-4"/></inertial>
  </link>
  <link name="a1"><inertial><origin xyz="0.01 0 0.02" rpy="0.1 0 0"/><mass value="0.05"/><inertia ixx="2e-5" ixy="1e-6" ixz="0" iyy="2e-5" iyz="0" izz="1e-5"/></inertial></link>
  <link name="a2"><inertial><origin xyz="0 0.005 0.02"/><mass value="0.04"/><inertia ixx="1.5e-5" ixy="0" ixz="1e-6" iyy="1.5e-5" iyz="0" izz="8e-6"/></inertial></link>
  <link name="a3"><inertial><origin xyz="0 0 0.015"/><mass value="0.03"/><inertia ixx="1e-5" ixy="0" ixz="0" iyy="1e-5" iyz="5e-7" izz="5e-6"/></inertial></link>
  <link name="a_tip"/>
  <link name="b1"><inertial><origin xyz="0.01 0 0.02"/><mass value="0.05"/><inertia ixx="2e-5" ixy="0" ixz="0" iyy="2e-5" iyz="1e-6" izz="1e-5"/></inertial></link>
  <link name="b2"><inertial><origin xyz="0 0.005 0.02"/><mass value="0.04"/><inertia ixx="1.5e-5" ixy="0" ixz="0" iyy="1.5e-5" iyz="0" izz="8e-6"/></inertial></link>
  <link name="b3"><inertial><origin xyz="0 0 0.015" rpy="0 0.2 0"/><mass value="0.03"/><inertia ixx="1e-5" ixy="0" ixz="0" iyy="1e-5" iyz="0" izz="5e-6"/></inertial></link>
  <joint name="a_j1" type="revolute">
    <parent link="palm"/><child link="a1"/>
    <origin xyz="0.02 0 0.05" rpy="0 0 3.1415853"/><axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
  <joint name="a_j2" type="revolute">
    <parent link="a1"/><child link="a2"/>
    <origin xyz="0 0 0.045" rpy="1.57079632679 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
  <joint name="a_j3" type="revolute">
    <parent link="a2"/><child link="a3"/>
    <origin xyz="0 0.04 0" rpy="1.5707963267948966 0 0.3"/><axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
  <joint name="a_tip_joint" type="fixed">
    <parent link="a3"/><child link="a_tip"/>
    <origin xyz="0 0 0.03"/>
  </joint>
  <joint name="b_j1" type="revolute">
    <parent link="palm"/><child link="b1"/>
    <origin xyz="-0.02 0 0.05" quat_xyzw="0 0 0.9999999999932469 0.000003674794897"/><axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
  <joint name="b_j2" type="revolute">
    <parent link="b1"/><child link="b2"/>
    <origin xyz="0 1e-17 0.045"/><axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
  <joint name="b_j3" type="revolute">
    <parent link="b2"/><child link="b3"/>
    <origin xyz="0 0 0.04" rpy="0.2 0 0"/><axis xyz="0 1e-17 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
</robot>
