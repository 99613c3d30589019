<!-- <compiler boundmass boundinertia balanceinertia>: a massless body in the chain, thin bodies
     whose principal moments fall below the bound, raised as MuJoCo raises them, and one whose
     moments break the triangle inequality, balanced. -->
<mujoco model="bounds">
  <compiler angle="radian" boundmass="0.05" boundinertia="0.002" balanceinertia="true"/>
  <worldbody>
    <body name="a" pos="0 0 0.2">
      <joint name="ja" axis="0 0 1"/>
      <geom type="capsule" fromto="0 0 0 0.3 0.05 0" size="0.01"/>
      <body name="link" pos="0.3 0.05 0" euler="0.3 0.2 0.1">
        <joint name="jb" axis="0 1 0"/>
        <body name="b" pos="0.1 0 0">
          <joint name="jc" axis="1 0 0.3"/>
          <inertial pos="0.05 0.01 0" quat="0.9 0.3 -0.1 0.2" mass="0.4" diaginertia="0.004 0.0005 0.0038"/>
        </body>
        <body name="c" pos="0 0.1 0">
          <joint name="jd" axis="0 0 1"/>
          <inertial pos="0.02 0 0" quat="0.8 0 0.6 0" mass="0.3" diaginertia="0.01 0.0005 0.003"/>
          <site name="tip" pos="0.12 0 0"/>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
