<!--
  The shared workcell: a floor, a table whose top is the plane z = 0 with the arm's base at the
  origin on it, lights and the fixed front and side cameras. Included by every task scene.
-->
<mujoco>
  <asset>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.3 0.32 0.35" rgb2="0.25 0.27 0.3"
             width="256" height="256"/>
    <material name="floor" texture="grid" texrepeat="8 8"/>
    <material name="table" rgba="0.55 0.45 0.35 1"/>
  </asset>
  <worldbody>
    <light pos="0.5 0 2" dir="0 0 -1" directional="true"/>
    <geom name="floor" type="plane" size="3 3 0.1" pos="0 0 -0.75" material="floor"/>
    <!-- table top: x in [-0.2, 0.9], y in [-0.45, 0.45], z = 0 -->
    <geom name="table" type="box" size="0.55 0.45 0.02" pos="0.35 0 -0.02" material="table"
          friction="0.8 0.005 0.0001"/>
    <camera name="front" pos="1.55 0 0.85" xyaxes="0 1 0 -0.45 0 0.89" fovy="55"/>
    <!-- the paper's third view: from the arm's left, looking across the table -->
    <camera name="side" pos="0.5 1.05 0.75" xyaxes="-1 0 0 0 -0.6 1" fovy="55"/>
  </worldbody>
</mujoco>
