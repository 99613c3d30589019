<!-- Included by features.xml: defaults and an asset. -->
<mujoco>
  <asset>
    <mesh name="upper_mesh" vertex="0 0 0  0.1 0 0  0 0.1 0  0 0 0.1"/>
  </asset>
  <default>
    <joint damping="0.1" armature="0.01"/>
    <geom density="1200"/>
    <default class="arm">
      <joint damping="0.2" frictionloss="0.05"/>
      <default class="stiff">
        <joint stiffness="5" springref="10"/>
      </default>
    </default>
  </default>
</mujoco>
