<!-- <compiler boundmass boundinertia>: a massless body in the chain and thin bodies whose
     principal moments fall below the bound, raised as MuJoCo raises them. -->
<mujoco model="bounds">
  <compiler angle="radian" boundmass="0.05" boundinertia="0.002"/>
  <worldbody>
    <body name="a" pos="0 0 0.2">
      <joint name="ja" axis="0 0 1"/>
      <geom type="capsule" fromto="0 0 0 0.3 0.05 0" size="0.01"/>
      <body name="link" pos="0.3 0.05 0" euler="0.3 0.2 0.1">
        <joint name="jb" axis="0 1 0"/>
        <body name="b" pos="0.1 0 0">
          <joint name="jc" axis="1 0 0.3"/>
          <inertial pos="0.05 0.01 0" quat="0.9 0.3 -0.1 0.2" mass="0.4" diaginertia="0.004 0.0005 0.0038"/>
          <site name="tip" pos="0.12 0 0"/>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
