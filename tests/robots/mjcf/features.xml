<!-- A fixed-base tree that writes every construct dyngen's MJCF reader takes, for the
     comparison with MuJoCo (tests/fixtures/make_mujoco.py). -->
<mujoco model="features">
  <compiler angle="degree" eulerseq="zyx"/>
  <option gravity="0.5 -1 -9.5"/>
  <include file="features_defaults.xml"/>
  <worldbody>
    <geom type="plane" size="2 2 0.1"/>
    <body name="base" pos="0.1 0 0.5" euler="10 -20 30" childclass="arm">
      <joint name="yaw" axis="0 0.3 1" pos="0.02 0 0" ref="15"/>
      <geom type="cylinder" size="0.05 0.1"/>
      <body name="upper" pos="0 0.05 0.1" axisangle="1 1 0 40">
        <!-- Two joints in one body, each about its own point. -->
        <joint name="shoulder_y" axis="0 1 0" pos="0 0 0.05"/>
        <joint name="shoulder_x" axis="1 0 0.2" pos="0.01 0 0.04" ref="-30"/>
        <inertial pos="0.01 0.02 0.15" mass="1.3" fullinertia="0.02 0.018 0.006 0.001 -0.002 0.0005"/>
        <geom type="mesh" mesh="upper_mesh"/>
        <body name="fore" pos="0 0 0.3" xyaxes="0 1 0 -1 0 0.2">
          <joint name="elbow" class="stiff" axis="0 1 0"/>
          <geom type="capsule" fromto="0 0 0 0.02 0.01 0.25" size="0.03" density="800"/>
          <geom type="box" pos="0.01 0 0.2" size="0.02 0.03 0.04" mass="0.2" euler="5 10 15"/>
          <body name="slider" pos="0 0 0.25" zaxis="0.2 -0.1 1">
            <joint name="extend" type="slide" axis="0.1 0 1" ref="0.05" armature="0.02" damping="0.3" frictionloss="0.1"/>
            <geom type="ellipsoid" size="0.03 0.02 0.05"/>
            <frame pos="0 0.02 0.1" euler="0 90 0">
              <body name="welded" pos="0.01 0 0">
                <geom type="sphere" size="0.02" mass="0.05"/>
                <body name="tip_body" pos="0 0 0.05">
                  <joint name="wrist" axis="1 0 0" springref="20" stiffness="2"/>
                  <geom type="box" size="0.01 0.01 0.03" group="1"/>
                  <geom type="sphere" size="0.5" group="4"/>
                  <site name="tool" pos="0 0 0.04" quat="0 1 0 0"/>
                </body>
              </body>
            </frame>
          </body>
        </body>
      </body>
      <body name="side" pos="0 -0.1 0.05" quat="0.7 0 0.7 0">
        <joint name="side_hinge" axis="0 0 1" damping="0.05"/>
        <geom type="box" size="0.05 0.02 0.02" pos="0.05 0 0"/>
        <site name="side_tip" pos="0.1 0 0"/>
      </body>
    </body>
  </worldbody>
</mujoco>
