<!--
  fathom ROV manipulator: a 6-DoF arm on an ROV base. The world frame is the ROV body frame
  (x forward, z up). Loaded by MuJoCo (through valve_scene.xml) and by Pinocchio
  (pin.buildModelFromMJCF on this file alone: the scene's valve hinge would add a 7th joint).

  Kinematics: shoulder yaw (z), shoulder pitch (y), elbow pitch (y), forearm roll (x),
  wrist pitch (y), wrist roll (x); the last three axes meet at the wrist centre (spherical wrist).
  Positive pitch turns the arm downwards. Reach from the shoulder to the tool point ~1.0 m.

  The tool point is the site "tool" (a Pinocchio frame of the same name): its z axis is the
  approach direction out of the gripper, its x axis lies across the jaws. At q = 0 the tool frame
  has z = +x(world), x = +z(world).

  Every body has an explicit <inertial>: the geoms are visual only (contype = conaffinity = 0),
  and Pinocchio reads such geoms as massless.
-->
<mujoco model="fathom_rov_arm">
  <compiler angle="radian" autolimits="true" inertiafromgeom="false"/>
  <option timestep="0.001" integrator="implicitfast" gravity="0 0 -9.81"/>

  <default>
    <default class="arm">
      <joint type="hinge" damping="2.0" armature="0.01" limited="true"/>
      <geom contype="0" conaffinity="0" rgba="0.85 0.55 0.15 1"/>
      <default class="wrist">
        <joint damping="0.5" armature="0.01"/>
      </default>
    </default>
  </default>

  <worldbody>
    <!-- ROV hull (fixed: the world frame is the ROV frame) -->
    <body name="rov" pos="0 0 0">
      <inertial pos="0 0 0" mass="200" diaginertia="20 30 30"/>
      <geom type="box" size="0.6 0.4 0.3" contype="0" conaffinity="0" rgba="0.9 0.9 0.2 1"/>
      <!-- arm mounting plate; its pose is the "base" task frame -->
      <body name="arm_base" pos="0.65 0 -0.2">
        <inertial pos="0 0 0" mass="3" diaginertia="0.01 0.01 0.01"/>
        <geom class="arm" type="cylinder" size="0.07 0.05" pos="-0.03 0 0" zaxis="1 0 0" rgba="0.3 0.3 0.3 1"/>
        <site name="base" pos="0 0 0" size="0.01"/>

        <body name="link1" pos="0 0 0" childclass="arm">
          <joint name="j1" axis="0 0 1" range="-2.6 2.6"/>
          <inertial pos="0.04 0 0" mass="2.0" diaginertia="0.006 0.006 0.005"/>
          <geom type="cylinder" size="0.06 0.06"/>

          <body name="link2" pos="0.08 0 0">
            <joint name="j2" axis="0 1 0" range="-2.0 2.0"/>
            <inertial pos="0.225 0 0" mass="3.0" diaginertia="0.004 0.055 0.055"/>
            <geom type="capsule" size="0.045" fromto="0 0 0 0.45 0 0"/>

            <body name="link3" pos="0.45 0 0">
              <joint name="j3" axis="0 1 0" range="-2.6 2.6"/>
              <inertial pos="0.075 0 0" mass="1.5" diaginertia="0.002 0.004 0.004"/>
              <geom type="capsule" size="0.04" fromto="0 0 0 0.15 0 0"/>

              <body name="link4" pos="0.15 0 0">
                <joint name="j4" axis="1 0 0" range="-3.0 3.0" class="wrist"/>
                <inertial pos="0.125 0 0" mass="1.5" diaginertia="0.0015 0.009 0.009"/>
                <geom type="capsule" size="0.035" fromto="0 0 0 0.25 0 0"/>

                <body name="link5" pos="0.25 0 0">
                  <joint name="j5" axis="0 1 0" range="-2.2 2.2" class="wrist"/>
                  <inertial pos="0.03 0 0" mass="0.8" diaginertia="0.0008 0.001 0.001"/>
                  <geom type="cylinder" size="0.04 0.035" zaxis="0 1 0"/>

                  <body name="link6" pos="0.06 0 0">
                    <joint name="j6" axis="1 0 0" range="-3.14159 3.14159" class="wrist"/>
                    <inertial pos="0.06 0 0" mass="0.7" diaginertia="0.0006 0.0012 0.0012"/>
                    <geom type="cylinder" size="0.035 0.03" pos="0.03 0 0" zaxis="1 0 0"/>
                    <!-- jaws straddle the handle bar across the tool x axis -->
                    <geom type="box" size="0.05 0.01 0.012" pos="0.11 0.03 0"/>
                    <geom type="box" size="0.05 0.01 0.012" pos="0.11 -0.03 0"/>
                    <site name="tool" pos="0.12 0 0" quat="0 0.7071067811865476 0 0.7071067811865476" size="0.012" rgba="1 0 0 1"/>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <actuator>
    <motor name="m1" joint="j1" ctrlrange="-80 80"/>
    <motor name="m2" joint="j2" ctrlrange="-80 80"/>
    <motor name="m3" joint="j3" ctrlrange="-60 60"/>
    <motor name="m4" joint="j4" ctrlrange="-20 20"/>
    <motor name="m5" joint="j5" ctrlrange="-20 20"/>
    <motor name="m6" joint="j6" ctrlrange="-20 20"/>
  </actuator>
</mujoco>
