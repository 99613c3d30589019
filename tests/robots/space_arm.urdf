<?xml version="1.0"?>
<!-- Written from tests/robots/space_arm.toml by tests/fixtures/make_space_arm_urdf.py. -->
<robot name="space_arm">
  <link name="base">
    <inertial>
      <origin xyz="0.02 -0.01 0.05" rpy="0 0 0"/>
      <mass value="120.0"/>
      <inertia ixx="12.0" ixy="-0.3" ixz="0.2" iyy="10.0" iyz="0.1" izz="8.0"/>
    </inertial>
  </link>
  <link name="a1">
    <inertial>
      <origin xyz="0.0 0.02 0.1" rpy="0 0 0"/>
      <mass value="4.0"/>
      <inertia ixx="0.05" ixy="0.002" ixz="0.0" iyy="0.06" iyz="0.0" izz="0.02"/>
    </inertial>
  </link>
  <joint name="a1" type="revolute">
    <parent link="base"/>
    <child link="a1"/>
    <origin xyz="0.4 0.0 0.6" rpy="0.0 -0.0 0.2617993877991494"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" effort="100" velocity="3"/>
  </joint>
  <link name="a2">
    <inertial>
      <origin xyz="0.25 0.0 0.01" rpy="0 0 0"/>
      <mass value="3.0"/>
      <inertia ixx="0.01" ixy="0.0" ixz="-0.003" iyy="0.08" iyz="0.0" izz="0.08"/>
    </inertial>
  </link>
  <joint name="a2" type="revolute">
    <parent link="a1"/>
    <child link="a2"/>
    <origin xyz="0.05 0.03 1.8369701987210296e-18" rpy="-1.5707963267948966 -0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" effort="100" velocity="3"/>
  </joint>
  <link name="a3">
    <inertial>
      <origin xyz="0.0 0.01 -0.05" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.02" ixy="0.0" ixz="0.0" iyy="0.02" iyz="0.0" izz="0.001"/>
    </inertial>
  </link>
  <joint name="a3" type="prismatic">
    <parent link="a2"/>
    <child link="a3"/>
    <origin xyz="0.5 -0.1 6.123233995736766e-18" rpy="1.5707963267948966 -0.3 1.8941382397233586e-17"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.2" upper="0.4" effort="100" velocity="3"/>
  </joint>
  <link name="c1">
    <inertial>
      <origin xyz="0.03 0.0 0.01" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.001" ixy="0.0" ixz="0.0" iyy="0.002" iyz="0.0" izz="0.002"/>
    </inertial>
  </link>
  <joint name="c1" type="revolute">
    <parent link="a2"/>
    <child link="c1"/>
    <origin xyz="0.1555634918610405 0.12727922061357855 0.05" rpy="1.5707963267948966 -0.0 0.7853981633974483"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6179938779914944" upper="2.6179938779914944" effort="100" velocity="3"/>
  </joint>
  <link name="b1">
    <inertial>
      <origin xyz="0.1 0.0 0.02" rpy="0 0 0"/>
      <mass value="2.5"/>
      <inertia ixx="0.01" ixy="0.0" ixz="0.0" iyy="0.03" iyz="0.001" izz="0.03"/>
    </inertial>
  </link>
  <joint name="b1" type="revolute">
    <parent link="base"/>
    <child link="b1"/>
    <origin xyz="-0.06339745962155606 0.3098076211353316 -0.2" rpy="1.5707963267948966 -0.0 2.0943951023931953"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" effort="100" velocity="3"/>
  </joint>
  <link name="b2">
    <inertial>
      <origin xyz="0.05 0.01 0.0" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.002" ixy="0.0" ixz="0.0" iyy="0.004" iyz="0.0" izz="0.004"/>
    </inertial>
  </link>
  <joint name="b2" type="revolute">
    <parent link="b1"/>
    <child link="b2"/>
    <origin xyz="0.35 0.0 0.0" rpy="-1.0471975511965976 -0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6179938779914944" upper="2.6179938779914944" effort="100" velocity="3"/>
  </joint>
</robot>
