<!--
  Push Ball: push a ball with rolling friction (condim 6) into a goal zone on the table. The goal
  is a mocap body, so each entity's reset can move it; it has no collision geometry.
-->
<mujoco model="push_ball">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.002" integrator="implicit" cone="elliptic" impratio="10"/>
  <size nconmax="200" njmax="600"/>
  <visual>
    <global offwidth="640" offheight="480"/>
    <quality shadowsize="0" offsamples="0"/>
  </visual>
  <include file="table.xml"/>
  <include file="../robots/panda.xml"/>
  <worldbody>
    <body name="ball" pos="0.5 0 0.03">
      <freejoint name="ball"/>
      <geom name="ball" type="sphere" size="0.03" mass="0.1" condim="6"
            friction="0.8 0.005 0.001" rgba="0.15 0.35 0.85 1"/>
    </body>
    <body name="goal" mocap="true" pos="0.55 0.15 0.0005">
      <geom name="goal" type="cylinder" size="0.05 0.0005" contype="0" conaffinity="0"
            rgba="0.2 0.75 0.3 0.6"/>
    </body>
  </worldbody>
</mujoco>
