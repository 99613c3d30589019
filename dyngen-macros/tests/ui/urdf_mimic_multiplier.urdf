<?xml version="1.0"?>
<robot name="gripper">
  <link name="base"/>
  <link name="left"><inertial><mass value="0.1"/><inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4" iyz="0" izz="1e-4"/></inertial></link>
  <link name="right"><inertial><mass value="0.1"/><inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4" iyz="0" izz="1e-4"/></inertial></link>
  <joint name="left_joint" type="revolute">
    <parent link="base"/><child link="left"/><axis xyz="0 0 1"/>
  </joint>
  <joint name="right_joint" type="revolute">
    <parent link="base"/><child link="right"/><axis xyz="0 0 1"/>
    <mimic joint="left_joint" multiplier="0"/>
  </joint>
</robot>
