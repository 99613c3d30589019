<?xml version="1.0"?>
<!-- A synthetic 12-joint chain made by dyngen-tests' chain_urdf(12); regenerate, do not edit. -->
<robot name="chain12">
  <link name="base"/>
  <link name="link1">
    <inertial>
      <origin xyz="0.000 -0.015 0.050" rpy="0.000 0.200 0.000"/>
      <mass value="6.200"/>
      <inertia ixx="1.678541e-2" ixy="-8.889047e-4" ixz="4.028798e-3" iyy="1.799026e-2" iyz="2.873587e-3" izz="5.007658e-3"/>
    </inertial>
  </link>
  <joint name="j1" type="revolute">
    <parent link="base"/>
    <child link="link1"/>
    <origin xyz="0.000 0.030 0.120" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8" upper="2.8" effort="100" velocity="2"/>
    <dynamics damping="0.050" friction="0.000"/>
  </joint>
  <link name="link2">
    <inertial>
      <origin xyz="0.010 -0.015 0.060" rpy="0.100 0.200 0.100"/>
      <mass value="5.780"/>
      <inertia ixx="1.999226e-2" ixy="-1.486392e-3" ixz="3.578030e-3" iyy="1.963858e-2" iyz="5.354242e-3" izz="6.863482e-3"/>
    </inertial>
  </link>
  <joint name="j2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0.020 0.020 0.130" rpy="1.57079632679 0.03221088436 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.8" upper="2.8" effort="100" velocity="2"/>
    <dynamics damping="0.060" friction="0.100"/>
  </joint>
  <link name="link3">
    <inertial>
      <origin xyz="0.020 -0.015 0.070" rpy="0.000 0.200 0.200"/>
      <mass value="5.389"/>
      <inertia ixx="2.343131e-2" ixy="-1.533895e-3" ixz="2.275429e-3" iyy="2.048881e-2" iyz="7.798845e-3" izz="9.215773e-3"/>
    </inertial>
  </link>
  <joint name="j3" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0.040 0.030 0.140" rpy="0.2 0.0492724865 0"/>
    <axis xyz="0.48 -0.6 0.64"/>
    <limit lower="-2.8" upper="2.8" effort="100" velocity="2"/>
    <dynamics damping="0.070" friction="0.000"/>
  </joint>
  <link name="link4">
    <inertial>
      <origin xyz="0.000 -0.015 0.080" rpy="0.100 0.200 0.000"/>
      <mass value="5.026"/>
      <inertia ixx="2.576803e-2" ixy="-1.152479e-3" ixz="-1.127218e-4" iyy="2.027077e-2" iyz="1.024733e-2" izz="1.109168e-2"/>
    </inertial>
  </link>
  <joint name="j4" type="revolute">
    <parent link="link3"/>
    <child link="link4"/>
    <origin xyz="0.000 0.020 0.150" rpy="0 0.04316046833 -1.57079632679"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8" upper="2.8" effort="100" velocity="2"/>
    <dynamics damping="0.050" friction="0.100"/>
  </joint>
  <link name="link5">
    <inertial>
      <origin xyz="0.010 -0.015 0.050" rpy="0.000 0.200 0.100"/>
      <mass value="4.688"/>
      <inertia ixx="2.741340e-2" ixy="1.741399e-3" ixz="-2.346944e-3" iyy="1.864282e-2" iyz="1.193203e-2" izz="1.220700e-2"/>
    </inertial>
  </link>
  <joint name="j5" type="prismatic">
    <parent link="link4"/>
    <child link="link5"/>
    <origin xyz="0.020 0.030 0.120" rpy="0.1 0.01674940751 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.2" upper="0.4" effort="100" velocity="2"/>
    <dynamics damping="0.060" friction="0.000"/>
  </joint>
  <link name="link6">
    <inertial>
      <origin xyz="0.020 -0.015 0.060" rpy="0.100 0.200 0.200"/>
      <mass value="4.374"/>
      <inertia ixx="1.273335e-2" ixy="1.659889e-3" ixz="-2.085623e-3" iyy="9.513502e-3" iyz="4.633390e-3" izz="8.121273e-3"/>
    </inertial>
  </link>
  <joint name="j6" type="revolute">
    <parent link="link5"/>
    <child link="link6"/>
    <origin xyz="0.040 0.020 0.130" rpy="1.57079632679 -0.01753916138 0"/>
    <axis xyz="0 0.6 0.8"/>
    <limit lower="-2.8" upper="2.8" effort="100" velocity="2"/>
    <dynamics damping="0.070" friction="0.100"/>
  </joint>
  <link name="link7">
    <inertial>
      <origin xyz="0.000 -0.015 0.070" rpy="0.000 0.200 0.000"/>
      <mass value="4.082"/>
      <inertia ixx="1.291364e-2" ixy="2.771500e-3" ixz="-3.917101e-3" iyy="1.033758e-2" iyz="4.861889e-3" izz="1.001659e-2"/>
    </inertial>
  </link>
  <joint name="j7" type="revolute">
    <parent link="link6"/>
    <child link="link7"/>
    <origin xyz="0.000 0.030 0.140" rpy="0 -0.04357878862 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8" upper="2.8" effort="100" velocity="2"/>
    <dynamics damping="0.050" friction="0.000"/>
  </joint>
  <link name="bracket7">
    <inertial>
      <origin xyz="0.020 -0.015 0.060" rpy="0.100 0.200 0.200"/>
      <mass value="0.400"/>
      <inertia ixx="1.470033e-3" ixy="-5.445458e-4" ixz="2.075844e-4" iyy="7.386607e-4" iyz="3.774668e-4" izz="1.635040e-3"/>
    </inertial>
  </link>
  <joint name="fix7" type="fixed">
    <parent link="link7"/>
    <child link="bracket7"/>
    <origin xyz="0 0 0.05" rpy="0 0.3 0"/>
  </joint>
  <link name="link8">
    <inertial>
      <origin xyz="0.010 -0.015 0.080" rpy="0.100 0.200 0.100"/>
      <mass value="3.810"/>
      <inertia ixx="1.265467e-2" ixy="4.025222e-3" ixz="-5.205056e-3" iyy="1.259547e-2" iyz="4.294647e-3" izz="1.276554e-2"/>
    </inertial>
  </link>
  <joint name="j8" type="revolute">
    <parent link="bracket7"/>
    <child link="link8"/>
    <origin xyz="0.020 0.020 0.150" rpy="0.1 -0.04912263063 -1.57079632679"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.8" upper="2.8" effort="100" velocity="2"/>
    <dynamics damping="0.060" friction="0.100"/>
  </joint>
  <link name="link9">
    <inertial>
      <origin xyz="0.020 -0.015 0.050" rpy="0.000 0.200 0.200"/>
      <mass value="3.557"/>
      <inertia ixx="9.840616e-3" ixy="5.271731e-3" ixz="-5.895656e-3" iyy="1.507127e-2" iyz="3.755777e-3" izz="1.395726e-2"/>
    </inertial>
  </link>
  <joint name="j9" type="revolute">
    <parent link="link8"/>
    <child link="link9"/>
    <origin xyz="0.040 0.030 0.120" rpy="0.2 -0.03156333189 0"/>
    <axis xyz="-0.36 0.48 0.8"/>
    <limit lower="-2.8" upper="2.8" effort="100" velocity="2"/>
    <dynamics damping="0.070" friction="0.000"/>
  </joint>
  <link name="link10">
    <inertial>
      <origin xyz="0.000 -0.015 0.060" rpy="0.100 0.200 0.000"/>
      <mass value="3.322"/>
      <inertia ixx="7.319642e-3" ixy="4.807054e-3" ixz="-6.603692e-3" iyy="1.758062e-2" iyz="2.363008e-3" izz="1.663057e-2"/>
    </inertial>
  </link>
  <joint name="j10" type="prismatic">
    <parent link="link9"/>
    <child link="link10"/>
    <origin xyz="0.000 0.020 0.130" rpy="1.57079632679 0.00084069502 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.2" upper="0.4" effort="100" velocity="2"/>
    <dynamics damping="0.050" friction="0.100"/>
  </joint>
  <link name="link11">
    <inertial>
      <origin xyz="0.010 -0.015 0.070" rpy="0.000 0.200 0.100"/>
      <mass value="3.104"/>
      <inertia ixx="3.646083e-3" ixy="1.145788e-3" ixz="-2.413125e-3" iyy="9.098687e-3" iyz="2.279737e-4" izz="9.067327e-3"/>
    </inertial>
  </link>
  <joint name="j11" type="revolute">
    <parent link="link10"/>
    <child link="link11"/>
    <origin xyz="0.020 0.030 0.140" rpy="0.1 0.03284932994 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.8" upper="2.8" effort="100" velocity="2"/>
    <dynamics damping="0.060" friction="0.000"/>
  </joint>
  <link name="link12">
    <inertial>
      <origin xyz="0.020 -0.015 0.080" rpy="0.100 0.200 0.200"/>
      <mass value="2.901"/>
      <inertia ixx="3.568400e-3" ixy="8.651894e-5" ixz="-2.108451e-3" iyy="1.080581e-2" iyz="-2.490484e-4" izz="1.098495e-2"/>
    </inertial>
  </link>
  <joint name="j12" type="revolute">
    <parent link="link11"/>
    <child link="link12"/>
    <origin xyz="0.040 0.020 0.150" rpy="0.2 0.04940841169 -1.57079632679"/>
    <axis xyz="0.48 -0.6 0.64"/>
    <limit lower="-2.8" upper="2.8" effort="100" velocity="2"/>
    <dynamics damping="0.070" friction="0.100"/>
  </joint>
</robot>
