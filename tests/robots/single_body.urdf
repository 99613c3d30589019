<?xml version="1.0"?>
<!-- A single rigid body, for the floating base: no joint at all, its centre of mass off the
     link frame's origin and its inertial frame rotated (rpy), so that every term of the base's
     6x6 inertia is exercised. Written for dyngen's tests. -->
<robot name="single_body">
  <link name="body">
    <inertial>
      <origin xyz="0.05 -0.02 0.1" rpy="0.3 -0.2 0.5"/>
      <mass value="2.5"/>
      <inertia ixx="0.03" ixy="0.002" ixz="-0.001" iyy="0.05" iyz="0.003" izz="0.04"/>
    </inertial>
  </link>
</robot>
