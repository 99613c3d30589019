<?xml version="1.0"?>
<!-- Two fingers whose joints follow their first joint with multipliers other than 1 or -1, as
     underactuated hands couple them (Inspire's and PSYONIC's: 1.6, 2.4, 0.8...): the coupled
     joints turn by sin(m q + o) and cos(m q + o) of their own. dyngen's own test file. -->
<robot name="coupled_hand">
  <link name="palm">
    <inertial><origin xyz="0 0 0.04"/><mass value="0.4"/><inertia ixx="4e-4" ixy="0" ixz="0" iyy="3e-4" iyz="0" izz="2e-4"/></inertial>
  </link>
  <link name="a1_link">
    <inertial><origin xyz="0 0 0.02" rpy="0.1 0 0"/><mass value="0.05"/><inertia ixx="1e-5" ixy="1e-7" ixz="0" iyy="1.2e-5" iyz="0" izz="4e-6"/></inertial>
  </link>
  <link name="a2_link">
    <inertial><origin xyz="0.002 0 0.015"/><mass value="0.03"/><inertia ixx="5e-6" ixy="0" ixz="2e-7" iyy="6e-6" iyz="0" izz="2e-6"/></inertial>
  </link>
  <link name="a3_link">
    <inertial><origin xyz="0 0.001 0.01"/><mass value="0.02"/><inertia ixx="2e-6" ixy="0" ixz="0" iyy="2.5e-6" iyz="1e-8" izz="1e-6"/></inertial>
  </link>
  <link name="a_tip"/>
  <link name="b1_link">
    <inertial><origin xyz="0 0 0.025"/><mass value="0.06"/><inertia ixx="1.5e-5" ixy="0" ixz="0" iyy="1.4e-5" iyz="0" izz="5e-6"/></inertial>
  </link>
  <link name="b2_link">
    <inertial><origin xyz="0 0 0.02" rpy="0 0.2 0"/><mass value="0.04"/><inertia ixx="8e-6" ixy="0" ixz="0" iyy="7e-6" iyz="0" izz="3e-6"/></inertial>
  </link>
  <joint name="a1" type="revolute">
    <parent link="palm"/><child link="a1_link"/>
    <origin xyz="0.02 0 0.08" rpy="0 0 0.1"/><axis xyz="0 1 0"/>
    <limit lower="0" upper="1.5" effort="1" velocity="5"/>
  </joint>
  <joint name="a2" type="revolute">
    <parent link="a1_link"/><child link="a2_link"/>
    <origin xyz="0 0 0.045"/><axis xyz="0 1 0.2"/>
    <limit lower="0" upper="2.4" effort="1" velocity="5"/>
    <mimic joint="a1" multiplier="1.6" offset="0.1"/>
  </joint>
  <joint name="a3" type="revolute">
    <parent link="a2_link"/><child link="a3_link"/>
    <origin xyz="0 0 0.03"/><axis xyz="0 1 0"/>
    <limit lower="0" upper="1.2" effort="1" velocity="5"/>
    <mimic joint="a1" multiplier="0.8"/>
  </joint>
  <joint name="a_tip_joint" type="fixed">
    <parent link="a3_link"/><child link="a_tip"/><origin xyz="0 0 0.02"/>
  </joint>
  <joint name="b1" type="revolute">
    <parent link="palm"/><child link="b1_link"/>
    <origin xyz="-0.02 0.01 0.07" rpy="0.3 0 -0.2"/><axis xyz="1 0 0"/>
    <limit lower="-0.5" upper="1.0" effort="1" velocity="5"/>
  </joint>
  <joint name="b2" type="revolute">
    <parent link="b1_link"/><child link="b2_link"/>
    <origin xyz="0 0 0.05"/><axis xyz="0.6 0.8 0"/>
    <limit lower="-1.0" upper="0.5" effort="1" velocity="5"/>
    <mimic joint="b1" multiplier="-0.7" offset="-0.2"/>
  </joint>
</robot>
