<!--
  fathom valve scene: the ROV arm (rov_arm.xml, included) and a valve panel in front of it.

  The body "valve" IS the valve task frame: origin at the centre of the handle bar (the grasp
  point), z axis along the valve stem pointing out of the panel (towards the arm), x axis along
  the handle bar at valve angle 0. Its pose is set at load time (fathom.services.arm.scene edits
  the spec before compiling); the one below is the default.

  The handle turns on the hinge "valve_hinge" about the valve z axis, a quarter-turn valve with
  stops at 0 and 90 degrees, dry friction and damping. The weld "grasp" (inactive at start) ties
  the gripper link to the handle; the arm core activates it at runtime when the tool is at the
  handle and sets its relative pose to the current one so that it engages without a jump.
-->
<mujoco model="fathom_valve_scene">
  <include file="rov_arm.xml"/>

  <visual>
    <global offwidth="640" offheight="480"/>
    <quality shadowsize="0" offsamples="0"/>
  </visual>

  <worldbody>
    <light name="flood" pos="1.2 0 1.5" dir="0 0 -1" directional="true"/>
    <!-- the ROV camera for the direct-teleop baseline, aimed at the valve -->
    <camera name="arm_cam" pos="0.75 0.5 0.25" mode="targetbody" target="valve" fovy="55"/>

    <body name="valve" pos="1.5 0 -0.2" quat="0.7071067811865476 0 -0.7071067811865476 0">
      <inertial pos="0 0 -0.1" mass="10" diaginertia="0.1 0.1 0.1"/>
      <!-- panel plate behind the valve, and the stem -->
      <geom name="panel" type="box" size="0.25 0.25 0.01" pos="0 0 -0.09" contype="0" conaffinity="0" rgba="0.4 0.45 0.5 1"/>
      <geom name="stem" type="cylinder" size="0.012 0.04" pos="0 0 -0.04" contype="0" conaffinity="0" rgba="0.6 0.6 0.6 1"/>
      <body name="valve_handle" pos="0 0 0">
        <joint name="valve_hinge" type="hinge" axis="0 0 1" range="0 1.5707963267948966"
               limited="true" damping="0.5" frictionloss="0.3" armature="0.01"/>
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.0004 0.0004 0.0001"/>
        <geom name="handle_bar" type="capsule" size="0.012" fromto="-0.07 0 0 0.07 0 0" contype="0" conaffinity="0" rgba="0.8 0.1 0.1 1"/>
        <site name="handle" pos="0 0 0" size="0.01"/>
      </body>
    </body>
  </worldbody>

  <equality>
    <weld name="grasp" body1="link6" body2="valve_handle" active="false"/>
  </equality>
</mujoco>
