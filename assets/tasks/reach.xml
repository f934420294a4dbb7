<!-- The arm alone on the table: controller tests and reaching. -->
<mujoco model="reach">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.002" integrator="implicit" cone="elliptic" impratio="10"/>
  <size nconmax="200" njmax="600"/>
  <visual>
    <global offwidth="640" offheight="480"/>
    <quality shadowsize="0" offsamples="0"/>
  </visual>
  <include file="table.xml"/>
  <include file="../robots/panda.xml"/>
</mujoco>
