<!-- A free-floating tree: branches off branches, a welded body mid-chain, inertia from geoms
     and from <inertial>, radians. -->
<mujoco model="free_tree">
  <compiler angle="radian" inertiafromgeom="auto"/>
  <worldbody>
    <geom type="plane" size="3 3 0.1"/>
    <body name="table" pos="1 0 0"><geom type="box" size="0.2 0.2 0.2"/></body>
    <body name="torso" pos="0 0 1" quat="0.8 0.1 0.3 -0.2">
      <freejoint name="root"/>
      <geom type="box" size="0.1 0.15 0.2" pos="0.01 0 0.02"/>
      <site name="imu" pos="0 0 0.1"/>
      <body name="leg" pos="0 0.1 -0.2" euler="0.1 0.2 0.3">
        <joint name="hip" axis="0 1 0" pos="0 0 0.02" damping="0.5"/>
        <geom type="capsule" fromto="0 0 0 0 0 -0.3" size="0.04"/>
        <body name="shin" pos="0 0 -0.3">
          <joint name="knee" axis="0.2 1 0" stiffness="10" springref="0.3"/>
          <inertial pos="0 0 -0.15" quat="0.9 0.1 -0.2 0.3" mass="0.8" diaginertia="0.01 0.011 0.002"/>
          <body name="foot" pos="0 0 -0.3">
            <geom type="sphere" size="0.03"/>
          </body>
        </body>
      </body>
      <body name="arm" pos="0 -0.15 0.15">
        <joint name="shoulder" axis="1 0 0"/>
        <joint name="shoulder_slide" type="slide" axis="0 0 1" ref="0.02"/>
        <geom type="cylinder" fromto="0 0 0 0 -0.2 0" size="0.03"/>
        <body name="hand" pos="0 -0.2 0">
          <joint name="finger_a" axis="0 0 1"/>
          <geom type="box" size="0.02 0.05 0.01" pos="0 -0.05 0"/>
          <site name="fingertip_a" pos="0 -0.1 0"/>
        </body>
        <body name="hand_b" pos="0 -0.2 0.02">
          <joint name="finger_b" axis="0 1 1"/>
          <geom type="ellipsoid" size="0.02 0.04 0.01"/>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
