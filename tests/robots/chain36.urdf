<?xml version="1.0"?>
<!-- A synthetic 36-joint chain made by dyngen-tests' chain_urdf(36); regenerate, do not edit. -->
<robot name="chain36">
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
  <link name="link13">
    <inertial>
      <origin xyz="0.000 -0.015 0.050" rpy="0.000 0.200 0.000"/>
      <mass value="2.712"/>
      <inertia ixx="1.957704e-3" ixy="-1.712205e-3" ixz="-1.619495e-3" iyy="1.121746e-2" iyz="-3.630293e-4" izz="1.145500e-2"/>
    </inertial>
  </link>
  <joint name="j13" type="revolute">
    <parent link="link12"/>
    <child link="link13"/>
    <origin xyz="0.000 0.030 0.120" rpy="0 0.0427299454 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8" upper="2.8" effort="100" velocity="2"/>
    <dynamics damping="0.050" friction="0.000"/>
  </joint>
  <link name="link14">
    <inertial>
      <origin xyz="0.010 -0.015 0.060" rpy="0.100 0.200 0.100"/>
      <mass value="2.536"/>
      <inertia ixx="3.160665e-3" ixy="-3.644388e-3" ixz="-6.897464e-4" iyy="1.154886e-2" iyz="-3.560713e-4" izz="1.312644e-2"/>
    </inertial>
  </link>
  <joint name="j14" type="revolute">
    <parent link="link13"/>
    <child link="link14"/>
    <origin xyz="0.020 0.020 0.130" rpy="1.57079632679 0.01595491812 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.8" upper="2.8" effort="100" velocity="2"/>
    <dynamics damping="0.060" friction="0.100"/>
  </joint>
  <link name="bracket14">
    <inertial>
      <origin xyz="0.000 -0.015 0.050" rpy="0.000 0.200 0.000"/>
      <mass value="0.400"/>
      <inertia ixx="1.896774e-3" ixy="3.326667e-4" ixz="-7.993413e-4" iyy="2.100618e-3" iyz="6.267143e-4" izz="9.159405e-4"/>
    </inertial>
  </link>
  <joint name="fix14" type="fixed">
    <parent link="link14"/>
    <child link="bracket14"/>
    <origin xyz="0 0 0.05" rpy="0 0.3 0"/>
  </joint>
  <link name="link15">
    <inertial>
      <origin xyz="0.020 -0.015 0.070" rpy="0.000 0.200 0.200"/>
      <mass value="2.372"/>
      <inertia ixx="5.320580e-3" ixy="-5.335596e-3" ixz="3.570021e-4" iyy="1.107566e-2" iyz="8.012135e-5" izz="1.458394e-2"/>
    </inertial>
  </link>
  <joint name="j15" type="prismatic">
    <parent link="bracket14"/>
    <child link="link15"/>
    <origin xyz="0.040 0.030 0.140" rpy="0.2 -0.01832395646 0"/>
    <axis xyz="0 0.6 0.8"/>
    <limit lower="-0.2" upper="0.4" effort="100" velocity="2"/>
    <dynamics damping="0.070" friction="0.000"/>
  </joint>
  <link name="link16">
    <inertial>
      <origin xyz="0.000 -0.015 0.080" rpy="0.100 0.200 0.000"/>
      <mass value="2.220"/>
      <inertia ixx="4.027605e-3" ixy="-2.236897e-3" ixz="6.928620e-4" iyy="4.564973e-3" iyz="2.167575e-4" izz="7.318892e-3"/>
    </inertial>
  </link>
  <joint name="j16" type="revolute">
    <parent link="link15"/>
    <child link="link16"/>
    <origin xyz="0.000 0.020 0.150" rpy="0 -0.043984788 -1.57079632679"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8" upper="2.8" effort="100" velocity="2"/>
    <dynamics damping="0.050" friction="0.100"/>
  </joint>
  <link name="link17">
    <inertial>
      <origin xyz="0.010 -0.015 0.050" rpy="0.000 0.200 0.100"/>
      <mass value="2.079"/>
      <inertia ixx="5.184341e-3" ixy="-2.928779e-3" ixz="8.464555e-4" iyy="3.836680e-3" iyz="1.043908e-3" izz="7.250367e-3"/>
    </inertial>
  </link>
  <joint name="j17" type="revolute">
    <parent link="link16"/>
    <child link="link17"/>
    <origin xyz="0.020 0.030 0.120" rpy="0.1 -0.04895888646 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.8" upper="2.8" effort="100" velocity="2"/>
    <dynamics damping="0.060" friction="0.000"/>
  </joint>
  <link name="link18">
    <inertial>
      <origin xyz="0.020 -0.015 0.060" rpy="0.100 0.200 0.200"/>
      <mass value="1.947"/>
      <inertia ixx="7.156396e-3" ixy="-2.650952e-3" ixz="1.010560e-3" iyy="3.595939e-3" iyz="1.837580e-3" izz="7.959683e-3"/>
    </inertial>
  </link>
  <joint name="j18" type="revolute">
    <parent link="link17"/>
    <child link="link18"/>
    <origin xyz="0.040 0.020 0.130" rpy="1.57079632679 -0.03090685561 0"/>
    <axis xyz="-0.36 0.48 0.8"/>
    <limit lower="-2.8" upper="2.8" effort="100" velocity="2"/>
    <dynamics damping="0.070" friction="0.100"/>
  </joint>
  <link name="link19">
    <inertial>
      <origin xyz="0.000 -0.015 0.070" rpy="0.000 0.200 0.000"/>
      <mass value="1.825"/>
      <inertia ixx="8.645738e-3" ixy="-1.824172e-3" ixz="1.075628e-3" iyy="3.224052e-3" iyz="2.842186e-3" izz="8.356919e-3"/>
    </inertial>
  </link>
  <joint name="j19" type="revolute">
    <parent link="link18"/>
    <child link="link19"/>
    <origin xyz="0.000 0.030 0.140" rpy="0 0.00168115236 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8" upper="2.8" effort="100" velocity="2"/>
    <dynamics damping="0.050" friction="0.000"/>
  </joint>
  <link name="link20">
    <inertial>
      <origin xyz="0.010 -0.015 0.080" rpy="0.100 0.200 0.100"/>
      <mass value="1.711"/>
      <inertia ixx="1.012801e-2" ixy="-6.688032e-4" ixz="6.476475e-4" iyy="3.816089e-3" iyz="3.787279e-3" izz="8.605201e-3"/>
    </inertial>
  </link>
  <joint name="j20" type="prismatic">
    <parent link="link19"/>
    <child link="link20"/>
    <origin xyz="0.020 0.020 0.150" rpy="0.1 0.03347848811 -1.57079632679"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.2" upper="0.4" effort="100" velocity="2"/>
    <dynamics damping="0.060" friction="0.100"/>
  </joint>
  <link name="link21">
    <inertial>
      <origin xyz="0.020 -0.015 0.050" rpy="0.000 0.200 0.200"/>
      <mass value="1.605"/>
      <inertia ixx="4.894115e-3" ixy="1.668637e-4" ixz="-1.507784e-4" iyy="2.264824e-3" iyz="1.744158e-3" izz="3.639205e-3"/>
    </inertial>
  </link>
  <joint name="j21" type="revolute">
    <parent link="link20"/>
    <child link="link21"/>
    <origin xyz="0.040 0.030 0.120" rpy="0.2 0.04953036778 0"/>
    <axis xyz="0.48 -0.6 0.64"/>
    <limit lower="-2.8" upper="2.8" effort="100" velocity="2"/>
    <dynamics damping="0.070" friction="0.000"/>
  </joint>
  <link name="bracket21">
    <inertial>
      <origin xyz="0.010 -0.015 0.080" rpy="0.100 0.200 0.100"/>
      <mass value="0.400"/>
      <inertia ixx="1.579095e-3" ixy="4.223279e-5" ixz="1.631952e-4" iyy="1.349107e-3" iyz="-3.023857e-4" izz="5.027307e-4"/>
    </inertial>
  </link>
  <joint name="fix21" type="fixed">
    <parent link="link21"/>
    <child link="bracket21"/>
    <origin xyz="0 0 0.05" rpy="0 0.3 0"/>
  </joint>
  <link name="link22">
    <inertial>
      <origin xyz="0.000 -0.015 0.060" rpy="0.100 0.200 0.000"/>
      <mass value="1.507"/>
      <inertia ixx="5.169439e-3" ixy="7.095631e-4" ixz="-5.239236e-4" iyy="3.031805e-3" iyz="2.231079e-3" izz="3.704473e-3"/>
    </inertial>
  </link>
  <joint name="j22" type="revolute">
    <parent link="bracket21"/>
    <child link="link22"/>
    <origin xyz="0.000 0.020 0.130" rpy="1.57079632679 0.04228734156 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8" upper="2.8" effort="100" velocity="2"/>
    <dynamics damping="0.050" friction="0.100"/>
  </joint>
  <link name="link23">
    <inertial>
      <origin xyz="0.010 -0.015 0.070" rpy="0.000 0.200 0.100"/>
      <mass value="1.416"/>
      <inertia ixx="5.595727e-3" ixy="1.030417e-3" ixz="-1.104262e-3" iyy="4.330036e-3" iyz="2.383575e-3" izz="3.796668e-3"/>
    </inertial>
  </link>
  <joint name="j23" type="revolute">
    <parent link="link22"/>
    <child link="link23"/>
    <origin xyz="0.020 0.030 0.140" rpy="0.1 0.01515591784 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.8" upper="2.8" effort="100" velocity="2"/>
    <dynamics damping="0.060" friction="0.000"/>
  </joint>
  <link name="link24">
    <inertial>
      <origin xyz="0.020 -0.015 0.080" rpy="0.100 0.200 0.200"/>
      <mass value="1.330"/>
      <inertia ixx="5.961324e-3" ixy="1.088553e-3" ixz="-1.728332e-3" iyy="5.783197e-3" iyz="2.287289e-3" izz="3.790047e-3"/>
    </inertial>
  </link>
  <joint name="j24" type="revolute">
    <parent link="link23"/>
    <child link="link24"/>
    <origin xyz="0.040 0.020 0.150" rpy="0.2 -0.01910357086 -1.57079632679"/>
    <axis xyz="0 0.6 0.8"/>
    <limit lower="-2.8" upper="2.8" effort="100" velocity="2"/>
    <dynamics damping="0.070" friction="0.100"/>
  </joint>
  <link name="link25">
    <inertial>
      <origin xyz="0.000 -0.015 0.050" rpy="0.000 0.200 0.000"/>
      <mass value="1.251"/>
      <inertia ixx="5.933761e-3" ixy="1.040695e-3" ixz="-2.500614e-3" iyy="6.571455e-3" iyz="1.960577e-3" izz="2.865376e-3"/>
    </inertial>
  </link>
  <joint name="j25" type="prismatic">
    <parent link="link24"/>
    <child link="link25"/>
    <origin xyz="0.000 0.030 0.120" rpy="0 -0.04437835168 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.2" upper="0.4" effort="100" velocity="2"/>
    <dynamics damping="0.050" friction="0.000"/>
  </joint>
  <link name="link26">
    <inertial>
      <origin xyz="0.010 -0.015 0.060" rpy="0.100 0.200 0.100"/>
      <mass value="1.178"/>
      <inertia ixx="2.955953e-3" ixy="1.969853e-4" ixz="-1.105902e-3" iyy="3.504167e-3" iyz="5.116291e-4" izz="1.521841e-3"/>
    </inertial>
  </link>
  <joint name="j26" type="revolute">
    <parent link="link25"/>
    <child link="link26"/>
    <origin xyz="0.020 0.020 0.130" rpy="1.57079632679 -0.04878130027 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.8" upper="2.8" effort="100" velocity="2"/>
    <dynamics damping="0.060" friction="0.100"/>
  </joint>
  <link name="link27">
    <inertial>
      <origin xyz="0.020 -0.015 0.070" rpy="0.000 0.200 0.200"/>
      <mass value="1.109"/>
      <inertia ixx="3.581998e-3" ixy="-1.245601e-5" ixz="-1.244129e-3" iyy="4.198929e-3" iyz="1.899491e-4" izz="1.603025e-3"/>
    </inertial>
  </link>
  <joint name="j27" type="revolute">
    <parent link="link26"/>
    <child link="link27"/>
    <origin xyz="0.040 0.030 0.140" rpy="0.2 -0.03024164112 0"/>
    <axis xyz="-0.36 0.48 0.8"/>
    <limit lower="-2.8" upper="2.8" effort="100" velocity="2"/>
    <dynamics damping="0.070" friction="0.000"/>
  </joint>
  <link name="link28">
    <inertial>
      <origin xyz="0.000 -0.015 0.080" rpy="0.100 0.200 0.000"/>
      <mass value="1.046"/>
      <inertia ixx="4.221622e-3" ixy="-3.315132e-4" ixz="-1.269878e-3" iyy="4.621325e-3" iyz="-1.849006e-4" izz="1.439282e-3"/>
    </inertial>
  </link>
  <joint name="j28" type="revolute">
    <parent link="link27"/>
    <child link="link28"/>
    <origin xyz="0.000 0.020 0.150" rpy="0 0.00252113439 -1.57079632679"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8" upper="2.8" effort="100" velocity="2"/>
    <dynamics damping="0.050" friction="0.100"/>
  </joint>
  <link name="bracket28">
    <inertial>
      <origin xyz="0.020 -0.015 0.070" rpy="0.000 0.200 0.200"/>
      <mass value="0.400"/>
      <inertia ixx="1.497081e-3" ixy="-5.103257e-4" ixz="6.245229e-4" iyy="1.624664e-3" iyz="5.928125e-4" izz="1.435322e-3"/>
    </inertial>
  </link>
  <joint name="fix28" type="fixed">
    <parent link="link28"/>
    <child link="bracket28"/>
    <origin xyz="0 0 0.05" rpy="0 0.3 0"/>
  </joint>
  <link name="link29">
    <inertial>
      <origin xyz="0.010 -0.015 0.050" rpy="0.000 0.200 0.100"/>
      <mass value="0.986"/>
      <inertia ixx="4.710184e-3" ixy="-2.282759e-4" ixz="-1.120763e-3" iyy="4.863548e-3" iyz="-7.787089e-4" izz="1.041180e-3"/>
    </inertial>
  </link>
  <joint name="j29" type="revolute">
    <parent link="bracket28"/>
    <child link="link29"/>
    <origin xyz="0.020 0.030 0.120" rpy="0.1 0.034098181 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.8" upper="2.8" effort="100" velocity="2"/>
    <dynamics damping="0.060" friction="0.000"/>
  </joint>
  <link name="link30">
    <inertial>
      <origin xyz="0.020 -0.015 0.060" rpy="0.100 0.200 0.200"/>
      <mass value="0.931"/>
      <inertia ixx="5.521224e-3" ixy="-1.969400e-4" ixz="-6.683973e-4" iyy="5.258251e-3" iyz="-1.213397e-3" izz="1.151177e-3"/>
    </inertial>
  </link>
  <joint name="j30" type="prismatic">
    <parent link="link29"/>
    <child link="link30"/>
    <origin xyz="0.040 0.020 0.130" rpy="1.57079632679 0.04963832029 0"/>
    <axis xyz="0.48 -0.6 0.64"/>
    <limit lower="-0.2" upper="0.4" effort="100" velocity="2"/>
    <dynamics damping="0.070" friction="0.100"/>
  </joint>
  <link name="link31">
    <inertial>
      <origin xyz="0.000 -0.015 0.070" rpy="0.000 0.200 0.000"/>
      <mass value="0.880"/>
      <inertia ixx="2.834337e-3" ixy="-5.717898e-5" ixz="6.303246e-6" iyy="2.398215e-3" iyz="-5.499949e-4" izz="8.261914e-4"/>
    </inertial>
  </link>
  <joint name="j31" type="revolute">
    <parent link="link30"/>
    <child link="link31"/>
    <origin xyz="0.000 0.030 0.140" rpy="0 0.04183278193 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8" upper="2.8" effort="100" velocity="2"/>
    <dynamics damping="0.050" friction="0.000"/>
  </joint>
  <link name="link32">
    <inertial>
      <origin xyz="0.010 -0.015 0.080" rpy="0.100 0.200 0.100"/>
      <mass value="0.833"/>
      <inertia ixx="3.286850e-3" ixy="8.790654e-5" ixz="3.396868e-4" iyy="2.808135e-3" iyz="-6.294086e-4" izz="1.046422e-3"/>
    </inertial>
  </link>
  <joint name="j32" type="revolute">
    <parent link="link31"/>
    <child link="link32"/>
    <origin xyz="0.020 0.020 0.150" rpy="0.1 0.01435263257 -1.57079632679"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.8" upper="2.8" effort="100" velocity="2"/>
    <dynamics damping="0.060" friction="0.100"/>
  </joint>
  <link name="link33">
    <inertial>
      <origin xyz="0.020 -0.015 0.050" rpy="0.000 0.200 0.200"/>
      <mass value="0.788"/>
      <inertia ixx="3.190226e-3" ixy="2.081772e-4" ixz="7.483111e-4" iyy="3.261990e-3" iyz="-7.148006e-4" izz="9.521088e-4"/>
    </inertial>
  </link>
  <joint name="j33" type="revolute">
    <parent link="link32"/>
    <child link="link33"/>
    <origin xyz="0.040 0.030 0.120" rpy="0.2 -0.01987778416 0"/>
    <axis xyz="0 0.6 0.8"/>
    <limit lower="-2.8" upper="2.8" effort="100" velocity="2"/>
    <dynamics damping="0.070" friction="0.000"/>
  </joint>
  <link name="link34">
    <inertial>
      <origin xyz="0.000 -0.015 0.060" rpy="0.100 0.200 0.000"/>
      <mass value="0.747"/>
      <inertia ixx="3.318066e-3" ixy="2.908585e-4" ixz="1.236326e-3" iyy="3.643276e-3" iyz="-5.310722e-4" izz="1.132539e-3"/>
    </inertial>
  </link>
  <joint name="j34" type="revolute">
    <parent link="link33"/>
    <child link="link34"/>
    <origin xyz="0.000 0.020 0.130" rpy="1.57079632679 -0.04475936839 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8" upper="2.8" effort="100" velocity="2"/>
    <dynamics damping="0.050" friction="0.100"/>
  </joint>
  <link name="link35">
    <inertial>
      <origin xyz="0.010 -0.015 0.070" rpy="0.000 0.200 0.100"/>
      <mass value="0.709"/>
      <inertia ixx="3.361356e-3" ixy="2.083424e-4" ixz="1.638239e-3" iyy="4.207684e-3" iyz="-2.069614e-4" izz="1.570596e-3"/>
    </inertial>
  </link>
  <joint name="j35" type="prismatic">
    <parent link="link34"/>
    <child link="link35"/>
    <origin xyz="0.020 0.030 0.140" rpy="0.1 -0.04858992229 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.2" upper="0.4" effort="100" velocity="2"/>
    <dynamics damping="0.060" friction="0.000"/>
  </joint>
  <link name="bracket35">
    <inertial>
      <origin xyz="0.000 -0.015 0.060" rpy="0.100 0.200 0.000"/>
      <mass value="0.400"/>
      <inertia ixx="9.861965e-4" ixy="3.689716e-4" ixz="-2.543887e-5" iyy="4.309297e-4" iyz="3.878728e-7" izz="1.236207e-3"/>
    </inertial>
  </link>
  <joint name="fix35" type="fixed">
    <parent link="link35"/>
    <child link="bracket35"/>
    <origin xyz="0 0 0.05" rpy="0 0.3 0"/>
  </joint>
  <link name="link36">
    <inertial>
      <origin xyz="0.020 -0.015 0.080" rpy="0.100 0.200 0.200"/>
      <mass value="0.673"/>
      <inertia ixx="1.686266e-3" ixy="3.287229e-5" ixz="7.133520e-4" iyy="2.125715e-3" iyz="1.223769e-4" izz="1.220942e-3"/>
    </inertial>
  </link>
  <joint name="j36" type="revolute">
    <parent link="bracket35"/>
    <child link="link36"/>
    <origin xyz="0.040 0.020 0.150" rpy="0.2 -0.02956787649 -1.57079632679"/>
    <axis xyz="-0.36 0.48 0.8"/>
    <limit lower="-2.8" upper="2.8" effort="100" velocity="2"/>
    <dynamics damping="0.070" friction="0.100"/>
  </joint>
</robot>
