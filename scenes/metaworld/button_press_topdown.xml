<!-- button-press-topdown-v2 (upstream sawyer_button_press_topdown.xml): a button box whose red
     button points up. The task reads the button as its body origin + 0.193 m (the upstream
     offset), so the head's top sits 0.1935 above the origin, and 0.0935 above the `hole` site at
     rest; success (within 0.024 of the hole) needs a 7 cm press, which the 8.5 cm travel allows. -->
<mujoco model="lagea-button-press-topdown">
  <include file="common/base.xml"/>
  <include file="common/gripper.xml"/>
  <worldbody>
    <body name="box" pos="0 .85 .115">
      <geom name="housing" type="box" pos="0 0 -.0275" size=".12 .09 .0865" rgba=".82 .7 .15 1"/>
      <geom class="lg_visual" type="cylinder" pos="0 0 .062" size=".045 .003" rgba=".2 .2 .2 1"/>
      <site name="hole" pos="0 0 .1" size=".005" rgba="0 .8 0 0"/>
      <site name="buttonStart" pos="0 0 .1935" size=".005" rgba="0 .8 0 0"/>
      <body name="button">
        <joint name="btnbox_joint" type="slide" axis="0 0 1" range="-.085 0" limited="true"
               springref=".05" stiffness="5" damping="1"/>
        <inertial pos="0 0 .1835" mass=".01" diaginertia="1e-3 1e-3 1e-3"/>
        <geom name="btnGeom" type="cylinder" pos="0 0 .1835" size=".03 .01" rgba=".85 .1 .1 1"
              friction="1 .1 .002"/>
        <geom class="lg_visual" type="cylinder" pos="0 0 .12" size=".012 .055" rgba=".15 .15 .15 1"/>
      </body>
    </body>
  </worldbody>
</mujoco>
