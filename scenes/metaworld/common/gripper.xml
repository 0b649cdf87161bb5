<!-- A floating two-finger gripper driven by the mocap body through a weld, with the upstream
     element names (hand, mocap, rightclaw/leftclaw, rightpad/leftpad, r_close/l_close, the
     end-effector sites and the two hand cameras). In the hand frame x points along the fingers;
     the mocap orientation (1 0 1 0) turns it to point down. Pads open 0.1 apart. -->
<mujocoinclude>
  <worldbody>
    <body name="hand" pos="0 .6 .2" quat="1 0 1 0">
      <freejoint name="hand_free"/>
      <inertial pos="0 0 0" mass="1" diaginertia=".005 .005 .005"/>
      <camera name="behindGripper" mode="track" pos="0 0 -.5" quat="0 1 0 0" fovy="60"/>
      <camera name="gripperPOV" mode="track" pos="0 -.1 0" quat="-1 -1.3 0 0" fovy="90"/>
      <site name="endEffector" pos=".04 0 0" size=".01" rgba="1 1 1 0"/>
      <geom name="rail" type="box" pos="-.05 0 0" size=".005 .055 .005" rgba=".5 .5 .5 1"
            friction="2 .1 .002"/>
      <geom name="palm" class="lg_visual" type="box" pos="-.085 0 0" size=".03 .03 .03"
            rgba=".3 .3 .34 1"/>
      <body name="rightclaw" pos="0 -.05 0">
        <inertial pos="0 0 0" mass=".1" diaginertia="1e-4 1e-4 1e-4"/>
        <joint name="r_close" type="slide" axis="0 1 0" range="0 .04" limited="true" armature="100"
               damping="1000"/>
        <site name="rightEndEffector" pos=".045 0 0" size=".01" rgba="1 0 0 0"/>
        <body name="rightpad" pos="0 .003 0">
          <inertial pos="0 0 0" mass=".1" diaginertia="1e-4 1e-4 1e-4"/>
          <geom name="rightpad_geom" type="box" size=".045 .003 .015" rgba=".9 .9 .9 1" condim="4"
                margin=".001" friction="2 .1 .002" solimp=".95 .99 .01" solref=".01 1"/>
        </body>
      </body>
      <body name="leftclaw" pos="0 .05 0">
        <inertial pos="0 0 0" mass=".1" diaginertia="1e-4 1e-4 1e-4"/>
        <joint name="l_close" type="slide" axis="0 1 0" range="-.03 0" limited="true" armature="100"
               damping="1000"/>
        <site name="leftEndEffector" pos=".045 0 0" size=".01" rgba="1 0 0 0"/>
        <body name="leftpad" pos="0 -.003 0">
          <inertial pos="0 0 0" mass=".1" diaginertia="1e-4 1e-4 1e-4"/>
          <geom name="leftpad_geom" type="box" size=".045 .003 .015" rgba=".2 .8 .8 1" condim="4"
                margin=".001" friction="2 .1 .002" solimp=".95 .99 .01" solref=".01 1"/>
        </body>
      </body>
    </body>
    <body name="mocap" mocap="true" pos="0 .6 .2" quat="1 0 1 0">
      <site name="mocap" size=".01" rgba="0 .5 .5 0"/>
    </body>
  </worldbody>
  <actuator>
    <position name="r_close" joint="r_close" ctrllimited="true" ctrlrange="-1 1" kp="400"/>
    <position name="l_close" joint="l_close" ctrllimited="true" ctrlrange="-1 1" kp="400"/>
  </actuator>
  <equality>
    <weld name="hand_weld" body1="mocap" body2="hand" solref=".02 1"/>
  </equality>
  <contact>
    <!-- the pads touch each other only through a held object -->
    <exclude body1="rightpad" body2="leftpad"/>
  </contact>
</mujocoinclude>
