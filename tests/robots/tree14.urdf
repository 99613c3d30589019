<?xml version="1.0"?>
<!-- A synthetic 14-joint tree made by dyngen-tests' tree_urdf(); regenerate, do not edit. -->
<robot name="tree14">
  <link name="base"/>
  <link name="r_arm1">
    <inertial>
      <origin xyz="0.000 -0.015 0.050" rpy="0.000 0.200 0.000"/>
      <mass value="3.300"/>
      <inertia ixx="8.934172e-3" ixy="-4.731267e-4" ixz="2.144360e-3" iyy="9.575462e-3" iyz="1.529490e-3" izz="2.665366e-3"/>
    </inertial>
  </link>
  <joint name="r_arm1" type="revolute">
    <parent link="trunk2"/>
    <child link="r_arm1"/>
    <origin xyz="-0.030 0.040 0.100" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.5" upper="2.5" effort="50" velocity="2"/>
    <dynamics damping="0.040" friction="0.000"/>
  </joint>
  <link name="trunk1">
    <inertial>
      <origin xyz="0.010 -0.015 0.060" rpy="0.100 0.200 0.100"/>
      <mass value="3.000"/>
      <inertia ixx="1.037660e-2" ixy="-7.714836e-4" ixz="1.857109e-3" iyy="1.019304e-2" iyz="2.779018e-3" izz="3.562361e-3"/>
    </inertial>
  </link>
  <joint name="trunk1" type="revolute">
    <parent link="base"/>
    <child link="trunk1"/>
    <origin xyz="0.000 0.020 0.115" rpy="1.57079632679 0.05483288367 0.05"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="50" velocity="2"/>
    <dynamics damping="0.050" friction="0.050"/>
  </joint>
  <link name="l_arm2">
    <inertial>
      <origin xyz="0.020 -0.015 0.070" rpy="0.000 0.200 0.200"/>
      <mass value="2.730"/>
      <inertia ixx="1.186913e-2" ixy="-7.769942e-4" ixz="1.152618e-3" iyy="1.037860e-2" iyz="3.950504e-3" izz="4.668249e-3"/>
    </inertial>
  </link>
  <joint name="l_arm2" type="prismatic">
    <parent link="l_arm1"/>
    <child link="l_arm2"/>
    <origin xyz="0.030 0.040 0.130" rpy="0.3 0.06816933416 0.1"/>
    <axis xyz="0.48 -0.6 0.64"/>
    <limit lower="-0.1" upper="0.3" effort="50" velocity="2"/>
    <dynamics damping="0.060" friction="0.000"/>
  </joint>
  <link name="trunk2">
    <inertial>
      <origin xyz="0.000 -0.015 0.080" rpy="0.100 0.200 0.000"/>
      <mass value="2.487"/>
      <inertia ixx="1.275035e-2" ixy="-5.702615e-4" ixz="-5.577618e-5" iyy="1.003024e-2" iyz="5.070513e-3" izz="5.488308e-3"/>
    </inertial>
  </link>
  <joint name="trunk2" type="revolute">
    <parent link="trunk1"/>
    <child link="trunk2"/>
    <origin xyz="-0.030 0.020 0.145" rpy="0 0.02991659162 -1.57079632679"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.5" upper="2.5" effort="50" velocity="2"/>
    <dynamics damping="0.040" friction="0.050"/>
  </joint>
  <link name="l_arm1">
    <inertial>
      <origin xyz="0.010 -0.015 0.050" rpy="0.000 0.200 0.100"/>
      <mass value="2.268"/>
      <inertia ixx="1.326315e-2" ixy="8.425242e-4" ixz="-1.135499e-3" iyy="9.019773e-3" iyz="5.772958e-3" izz="5.905993e-3"/>
    </inertial>
  </link>
  <joint name="l_arm1" type="revolute">
    <parent link="trunk2"/>
    <child link="l_arm1"/>
    <origin xyz="0.000 0.040 0.100" rpy="0.15 -0.03097643103 0.2"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="50" velocity="2"/>
    <dynamics damping="0.050" friction="0.000"/>
  </joint>
  <link name="l_arm3">
    <inertial>
      <origin xyz="0.020 -0.015 0.060" rpy="0.100 0.200 0.200"/>
      <mass value="2.071"/>
      <inertia ixx="6.030172e-3" ixy="7.860787e-4" ixz="-9.876947e-4" iyy="4.505338e-3" iyz="2.194248e-3" izz="3.846016e-3"/>
    </inertial>
  </link>
  <link name="l_arm3_bracket">
    <inertial>
      <origin xyz="0.000 -0.015 0.050" rpy="0.000 0.200 0.000"/>
      <mass value="0.350"/>
      <inertia ixx="2.526929e-4" ixy="-2.210048e-4" ixz="-2.090382e-4" iyy="1.447906e-3" iyz="-4.685843e-5" izz="1.478567e-3"/>
    </inertial>
  </link>
  <joint name="l_arm3_fix" type="fixed">
    <parent link="l_arm2"/>
    <child link="l_arm3_bracket"/>
    <origin xyz="0.01 0 0.06" rpy="0.2 -0.4 0.1"/>
  </joint>
  <joint name="l_arm3" type="revolute">
    <parent link="l_arm3_bracket"/>
    <child link="l_arm3"/>
    <origin xyz="0.030 0.020 0.115" rpy="1.57079632679 -0.06842710824 0.25"/>
    <axis xyz="0 0.6 0.8"/>
    <limit lower="-2.5" upper="2.5" effort="50" velocity="2"/>
    <dynamics damping="0.060" friction="0.050"/>
  </joint>
  <link name="l_finger_b">
    <inertial>
      <origin xyz="0.000 -0.015 0.070" rpy="0.000 0.200 0.000"/>
      <mass value="1.894"/>
      <inertia ixx="5.992886e-3" ixy="1.286181e-3" ixz="-1.817825e-3" iyy="4.797405e-3" iyz="2.256277e-3" izz="4.648441e-3"/>
    </inertial>
  </link>
  <joint name="l_finger_b" type="revolute">
    <parent link="l_finger_a"/>
    <child link="l_finger_b"/>
    <origin xyz="-0.030 0.040 0.130" rpy="0 -0.05409351413 0.3"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.5" upper="2.5" effort="50" velocity="2"/>
    <dynamics damping="0.040" friction="0.000"/>
  </joint>
  <link name="l_finger_a">
    <inertial>
      <origin xyz="0.010 -0.015 0.080" rpy="0.100 0.200 0.100"/>
      <mass value="1.735"/>
      <inertia ixx="5.762018e-3" ixy="1.832794e-3" ixz="-2.370005e-3" iyy="5.735063e-3" iyz="1.955470e-3" izz="5.812502e-3"/>
    </inertial>
  </link>
  <joint name="l_finger_a" type="revolute">
    <parent link="l_arm2"/>
    <child link="l_finger_a"/>
    <origin xyz="0.000 0.020 0.145" rpy="0.15 0.00117697303 -1.57079632679"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="50" velocity="2"/>
    <dynamics damping="0.050" friction="0.050"/>
  </joint>
  <link name="r_arm2">
    <inertial>
      <origin xyz="0.020 -0.015 0.050" rpy="0.000 0.200 0.200"/>
      <mass value="1.591"/>
      <inertia ixx="4.402084e-3" ixy="2.358247e-3" ixz="-2.637352e-3" iyy="6.741956e-3" iyz="1.680102e-3" izz="6.243615e-3"/>
    </inertial>
  </link>
  <link name="r_arm2_bracket">
    <inertial>
      <origin xyz="0.000 -0.015 0.080" rpy="0.100 0.200 0.000"/>
      <mass value="0.350"/>
      <inertia ixx="6.349242e-4" ixy="-3.526314e-4" ixz="1.092249e-4" iyy="7.196365e-4" iyz="3.417032e-5" izz="1.153773e-3"/>
    </inertial>
  </link>
  <joint name="r_arm2_fix" type="fixed">
    <parent link="r_arm1"/>
    <child link="r_arm2_bracket"/>
    <origin xyz="0.01 0 0.06" rpy="0.2 -0.4 0.1"/>
  </joint>
  <joint name="r_arm2" type="revolute">
    <parent link="r_arm2_bracket"/>
    <child link="r_arm2"/>
    <origin xyz="0.030 0.040 0.100" rpy="0.3 0.05555675047 0.4"/>
    <axis xyz="-0.36 0.48 0.8"/>
    <limit lower="-2.5" upper="2.5" effort="50" velocity="2"/>
    <dynamics damping="0.060" friction="0.000"/>
  </joint>
  <link name="r_arm3">
    <inertial>
      <origin xyz="0.000 -0.015 0.060" rpy="0.100 0.200 0.000"/>
      <mass value="1.462"/>
      <inertia ixx="3.221471e-3" ixy="2.115648e-3" ixz="-2.906372e-3" iyy="7.737464e-3" iyz="1.039991e-3" izz="7.319334e-3"/>
    </inertial>
  </link>
  <joint name="r_arm3" type="revolute">
    <parent link="r_arm2"/>
    <child link="r_arm3"/>
    <origin xyz="-0.030 0.020 0.115" rpy="1.57079632679 0.06789228676 0.45"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.5" upper="2.5" effort="50" velocity="2"/>
    <dynamics damping="0.040" friction="0.050"/>
  </joint>
  <link name="aux1">
    <inertial>
      <origin xyz="0.010 -0.015 0.070" rpy="0.000 0.200 0.100"/>
      <mass value="1.346"/>
      <inertia ixx="1.581161e-3" ixy="4.968827e-4" ixz="-1.046476e-3" iyy="3.945739e-3" iyz="9.886314e-5" izz="3.932139e-3"/>
    </inertial>
  </link>
  <joint name="aux1" type="prismatic">
    <parent link="base"/>
    <child link="aux1"/>
    <origin xyz="0.000 0.040 0.130" rpy="0.15 0.02884829397 0.5"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.1" upper="0.3" effort="50" velocity="2"/>
    <dynamics damping="0.050" friction="0.000"/>
  </joint>
  <link name="aux2">
    <inertial>
      <origin xyz="0.020 -0.015 0.080" rpy="0.100 0.200 0.200"/>
      <mass value="1.241"/>
      <inertia ixx="1.527233e-3" ixy="3.702909e-5" ixz="-9.023921e-4" iyy="4.624760e-3" iyz="-1.065898e-4" izz="4.701431e-3"/>
    </inertial>
  </link>
  <joint name="aux2" type="revolute">
    <parent link="aux1"/>
    <child link="aux2"/>
    <origin xyz="0.030 0.020 0.145" rpy="0.3 -0.03202751256 -1.57079632679"/>
    <axis xyz="0.48 -0.6 0.64"/>
    <limit lower="-2.5" upper="2.5" effort="50" velocity="2"/>
    <dynamics damping="0.060" friction="0.050"/>
  </joint>
  <link name="l_arm4">
    <inertial>
      <origin xyz="0.000 -0.015 0.050" rpy="0.000 0.200 0.000"/>
      <mass value="1.147"/>
      <inertia ixx="8.283190e-4" ixy="-7.244466e-4" ixz="-6.852204e-4" iyy="4.746190e-3" iyz="-1.536004e-4" izz="4.846696e-3"/>
    </inertial>
  </link>
  <joint name="l_arm4" type="revolute">
    <parent link="l_arm3"/>
    <child link="l_arm4"/>
    <origin xyz="-0.030 0.040 0.100" rpy="0 -0.0686655361 0.6"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.5" upper="2.5" effort="50" velocity="2"/>
    <dynamics damping="0.040" friction="0.000"/>
  </joint>
  <link name="r_wrist">
    <inertial>
      <origin xyz="0.010 -0.015 0.060" rpy="0.100 0.200 0.100"/>
      <mass value="1.063"/>
      <inertia ixx="1.324410e-3" ixy="-1.527104e-3" ixz="-2.890237e-4" iyy="4.839307e-3" iyz="-1.492042e-4" izz="5.500356e-3"/>
    </inertial>
  </link>
  <joint name="r_wrist" type="revolute">
    <parent link="r_arm3"/>
    <child link="r_wrist"/>
    <origin xyz="0.000 0.020 0.115" rpy="1.57079632679 -0.05333885087 0.65"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="50" velocity="2"/>
    <dynamics damping="0.050" friction="0.050"/>
  </joint>
</robot>
