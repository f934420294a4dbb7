<!--
  Press Bell: a desk bell with a sprung button. Pressing the button more than its travel
  threshold from above succeeds; approaching from the side tips the light bell or knocks it away.
  The reset places the bell anywhere in a patch of the table (systems/tasks/press_bell).
-->
<mujoco model="press_bell">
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
    <body name="bell" pos="0.5 0 0">
      <freejoint name="bell"/>
      <!-- light and narrow: a push at button height tips it before it slides -->
      <geom name="bell_base" type="cylinder" size="0.045 0.012" pos="0 0 0.012" mass="0.15"
            friction="1.0 0.005 0.0001" rgba="0.35 0.3 0.25 1"/>
      <geom name="bell_dome" type="ellipsoid" size="0.042 0.042 0.036" pos="0 0 0.026" mass="0.05"
            rgba="0.85 0.72 0.3 1"/>
      <body name="bell_button" pos="0 0 0.07">
        <joint name="bell_button" type="slide" axis="0 0 1" range="-0.012 0" stiffness="150"
               damping="2"/>
        <geom name="bell_button" type="cylinder" size="0.012 0.008" mass="0.01"
              rgba="0.8 0.1 0.1 1"/>
      </body>
    </body>
  </worldbody>
</mujoco>
