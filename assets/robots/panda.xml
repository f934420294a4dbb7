<!--
  A Franka-Panda-like arm written from primitives for MuJoCo 2.2.2 (Debian bookworm).
  Kinematics, masses and inertias: the public Panda description (mujoco_menagerie
  franka_emika_panda/panda.xml); collision capsules: franka_ros franka_arm.xacro / franka_hand.xacro;
  joint and torque limits: franka_ros joint_limits.yaml. See ../shared/notes/simulation-and-geometry.md.

  Included by the task scenes (assets/tasks/*.xml), which set <option> and <size>.
  Joints are torque-controlled (motors); gravity and Coriolis are compensated by the controller
  (2.2.2 has no gravcomp). The two-finger gripper is one position servo on the finger tendon.
  Names the code relies on: joint1..joint7, finger_joint1/2, sites tcp and flange, sensors
  flange_force and flange_torque, cameras wrist and fingertips.
-->
<mujoco>
  <default>
    <default class="panda">
      <joint armature="0.1" damping="1" axis="0 0 1" range="-2.8973 2.8973"/>
      <geom type="capsule" contype="1" conaffinity="1" rgba="0.9 0.9 0.92 1"/>
      <default class="finger">
        <joint axis="0 1 0" type="slide" range="0 0.04" armature="0.01" damping="2"/>
        <geom type="box" friction="1.5 0.005 0.0001" solimp="0.95 0.99 0.001" solref="0.004 1"
              priority="1" condim="4" rgba="0.2 0.2 0.2 1"/>
      </default>
    </default>
  </default>

  <worldbody>
    <body name="link0" childclass="panda">
      <inertial pos="-0.041018 -0.00014 0.049974" mass="0.629769"
                fullinertia="0.00315 0.00388 0.004285 8.2904e-7 0.00015 8.2299e-6"/>
      <geom fromto="-0.09 0 0.06 -0.06 0 0.06" size="0.06"/>
      <body name="link1" pos="0 0 0.333">
        <inertial pos="0.003875 0.002081 -0.04762" mass="4.970684"
                  fullinertia="0.70337 0.70661 0.009117 -1.39e-4 0.006772 0.019169"/>
        <joint name="joint1"/>
        <geom fromto="0 0 -0.27 0 0 -0.05" size="0.06"/>
        <body name="link2" quat="1 -1 0 0">
          <inertial pos="-0.003141 -0.02872 0.003495" mass="0.646926"
                    fullinertia="0.007962 2.811e-2 2.5995e-2 -3.925e-3 1.0254e-2 7.04e-4"/>
          <joint name="joint2" range="-1.7628 1.7628"/>
          <geom fromto="0 0 -0.06 0 0 0.06" size="0.06"/>
          <body name="link3" pos="0 -0.316 0" quat="1 1 0 0">
            <inertial pos="2.7518e-2 3.9252e-2 -6.6502e-2" mass="3.228604"
                      fullinertia="3.7242e-2 3.6155e-2 1.083e-2 -4.761e-3 -1.1396e-2 -1.2805e-2"/>
            <joint name="joint3"/>
            <geom fromto="0 0 -0.22 0 0 -0.07" size="0.06"/>
            <body name="link4" pos="0.0825 0 0" quat="1 1 0 0">
              <inertial pos="-5.317e-2 1.04419e-1 2.7454e-2" mass="3.587895"
                        fullinertia="2.5853e-2 1.9552e-2 2.8323e-2 7.796e-3 -1.332e-3 8.641e-3"/>
              <joint name="joint4" range="-3.0718 -0.0698"/>
              <geom fromto="0 0 -0.06 0 0 0.06" size="0.06"/>
              <body name="link5" pos="-0.0825 0.384 0" quat="1 -1 0 0">
                <inertial pos="-1.1953e-2 4.1065e-2 -3.8437e-2" mass="1.225946"
                          fullinertia="3.5549e-2 2.9474e-2 8.627e-3 -2.117e-3 -4.037e-3 2.29e-4"/>
                <joint name="joint5"/>
                <geom fromto="0 0 -0.31 0 0 -0.21" size="0.06"/>
                <geom fromto="0 0.08 -0.2 0 0.08 -0.06" size="0.025"/>
                <body name="link6" quat="1 1 0 0">
                  <inertial pos="6.0149e-2 -1.4117e-2 -1.0517e-2" mass="1.666555"
                            fullinertia="1.964e-3 4.354e-3 5.433e-3 1.09e-4 -1.158e-3 3.41e-4"/>
                  <joint name="joint6" range="-0.0175 3.7525"/>
                  <geom fromto="0 0 -0.07 0 0 0.01" size="0.05"/>
                  <body name="link7" pos="0.088 0 0" quat="1 1 0 0">
                    <inertial pos="1.0517e-2 -4.252e-3 6.1597e-2" mass="0.735522"
                              fullinertia="1.2516e-2 1.0027e-2 4.815e-3 -4.28e-4 -1.196e-3 -7.41e-4"/>
                    <joint name="joint7"/>
                    <geom fromto="0 0 -0.06 0 0 0.08" size="0.04"/>
                    <geom fromto="0.0389 0.0389 0.082 0.0460 0.0460 0.082" size="0.03"/>
                    <body name="hand" pos="0 0 0.107" quat="0.9238795 0 0 -0.3826834">
                      <inertial pos="-0.01 0 0.03" mass="0.73" diaginertia="0.001 0.0025 0.0017"/>
                      <geom fromto="0 -0.05 0.04 0 0.05 0.04" size="0.04"/>
                      <site name="flange" pos="0 0 0" size="0.005"/>
                      <site name="tcp" pos="0 0 0.1034" size="0.005" rgba="1 0 0 1"/>
                      <camera name="wrist" pos="0.05 0 0.05" xyaxes="0 -1 0 -1 0 0" fovy="60"/>
                      <!-- beside the wrist camera, tilted 41 degrees to look at the fingertips (the
                           TCP 8.7 cm away, just above the picture's centre; the wrist camera has
                           it out of view), as a wrist camera that sees the gripper: what an image
                           classifier needs to see a contact -->
                      <camera name="fingertips" pos="0.06 0 0.04" xyaxes="0 -1 0 -0.759 0 -0.651"
                              fovy="40"/>
                      <body name="left_finger" pos="0 0 0.0584">
                        <inertial pos="0 0 0" mass="0.015" diaginertia="2.375e-6 2.375e-6 7.5e-7"/>
                        <joint name="finger_joint1" class="finger"/>
                        <geom name="left_pad" class="finger" size="0.00875 0.0076 0.00925"
                              pos="0 0.00758 0.04525"/>
                      </body>
                      <body name="right_finger" pos="0 0 0.0584" quat="0 0 0 1">
                        <inertial pos="0 0 0" mass="0.015" diaginertia="2.375e-6 2.375e-6 7.5e-7"/>
                        <joint name="finger_joint2" class="finger"/>
                        <geom name="right_pad" class="finger" size="0.00875 0.0076 0.00925"
                              pos="0 0.00758 0.04525"/>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <tendon>
    <fixed name="split">
      <joint joint="finger_joint1" coef="0.5"/>
      <joint joint="finger_joint2" coef="0.5"/>
    </fixed>
  </tendon>

  <contact>
    <!-- link0 has no joint, so it is welded to the world and the parent filter misses it -->
    <exclude body1="link0" body2="link1"/>
  </contact>

  <equality>
    <joint joint1="finger_joint1" joint2="finger_joint2" solimp="0.95 0.99 0.001" solref="0.005 1"/>
  </equality>

  <actuator>
    <motor name="actuator1" joint="joint1" ctrlrange="-87 87"/>
    <motor name="actuator2" joint="joint2" ctrlrange="-87 87"/>
    <motor name="actuator3" joint="joint3" ctrlrange="-87 87"/>
    <motor name="actuator4" joint="joint4" ctrlrange="-87 87"/>
    <motor name="actuator5" joint="joint5" ctrlrange="-12 12"/>
    <motor name="actuator6" joint="joint6" ctrlrange="-12 12"/>
    <motor name="actuator7" joint="joint7" ctrlrange="-12 12"/>
    <!-- ctrl 255 opens (tendon 0.04), 0 closes; stiffer than menagerie's so it holds the sand bag -->
    <general name="gripper" tendon="split" biastype="affine" ctrlrange="0 255" forcerange="-140 140"
             gainprm="0.3137255 0 0" biasprm="0 -2000 -100"/>
  </actuator>

  <sensor>
    <force name="flange_force" site="flange"/>
    <torque name="flange_torque" site="flange"/>
  </sensor>
</mujoco>
