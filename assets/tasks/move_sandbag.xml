<!--
  Move Sand Bag: grasp a deformable bag (a MuJoCo 2.2.2 composite ellipsoid shell: 50 bodies with
  slide joints, volume kept by a tendon) and put it down inside a bin. The bin is a mocap body,
  so each entity's reset can move it. nconmax/njmax are sized for the grasped bag (the notes
  measured maxuse_efc about 210 to 280).
-->
<mujoco model="move_sandbag">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.002" integrator="implicit" cone="elliptic" impratio="10"/>
  <size nconmax="500" njmax="1500"/>
  <visual>
    <global offwidth="640" offheight="480"/>
    <quality shadowsize="0" offsamples="0"/>
  </visual>
  <include file="table.xml"/>
  <include file="../robots/panda.xml"/>
  <worldbody>
    <!-- 0.125 x 0.05 x 0.05 m, about 0.2 kg -->
    <body name="sandbag" pos="0.5 -0.1 0.03">
      <freejoint name="sandbag"/>
      <composite type="ellipsoid" count="6 3 3" spacing="0.025" prefix="S">
        <geom type="capsule" size="0.0075 0.01" mass="0.004" friction="1.2 0.005 0.0001"
              rgba="0.76 0.6 0.42 1"/>
        <joint kind="main" solreffix="0.02 1" solimpfix="0.9 0.95 0.001" damping="0.05"/>
      </composite>
    </body>
    <!-- inner footprint 0.20 x 0.18 m, walls 0.05 m high -->
    <body name="bin" mocap="true" pos="0.5 0.2 0">
      <geom name="bin_wall_xn" type="box" size="0.005 0.095 0.025" pos="-0.105 0 0.025" rgba="0.3 0.45 0.6 1"/>
      <geom name="bin_wall_xp" type="box" size="0.005 0.095 0.025" pos="0.105 0 0.025" rgba="0.3 0.45 0.6 1"/>
      <geom name="bin_wall_yn" type="box" size="0.11 0.005 0.025" pos="0 -0.095 0.025" rgba="0.3 0.45 0.6 1"/>
      <geom name="bin_wall_yp" type="box" size="0.11 0.005 0.025" pos="0 0.095 0.025" rgba="0.3 0.45 0.6 1"/>
    </body>
  </worldbody>
</mujoco>
