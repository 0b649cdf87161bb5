<!-- door-open-v2 (upstream sawyer_door_pull.xml): a safe whose door hinges on its left edge and
     swings towards the robot. The task places body `door`; what it reads keeps the upstream
     geometry: the hinge `doorjoint` sits at door + (-0.185, -0.1, 0) with range -2..0 rad, and the
     handle bar (geom `handle`) at 0.38 m along the door, 0.11 m in front of it. Success
     (|handle x - goal x| <= 0.08, goal = door + (-0.3, -0.45, 0)) then holds for door angles of
     about -1.38..-1.82 rad, a little past square; the safe's left wall stops the door at -1.6. -->
<mujoco model="lagea-door-open">
  <compiler angle="radian"/>
  <include file="common/base.xml"/>
  <include file="common/gripper.xml"/>
  <asset>
    <material name="door_safe" rgba=".25 .27 .3 1"/>
    <material name="door_inside" rgba=".08 .08 .09 1"/>
    <material name="door_panel" rgba=".42 .5 .62 1"/>
    <material name="door_metal" rgba=".85 .85 .8 1"/>
  </asset>
  <worldbody>
    <body name="door" pos="0 .9 .15">
      <!-- the safe: an open-fronted box whose front plane is 0.1 in front of the body origin -->
      <body name="doorlockB">
        <geom name="safe_left" type="box" pos="-.205 0 0" size=".015 .105 .15" material="door_safe"/>
        <geom name="safe_right" type="box" pos=".205 0 0" size=".015 .105 .15" material="door_safe"/>
        <geom name="safe_top" type="box" pos="0 0 .138" size=".19 .105 .012" material="door_safe"/>
        <geom name="safe_bottom" type="box" pos="0 0 -.138" size=".19 .105 .012"
              material="door_safe"/>
        <geom name="safe_back" type="box" pos="0 .093 0" size=".19 .012 .126"
              material="door_inside"/>
        <!-- hinge on the left front edge; negative angles swing the door out towards -y -->
        <body name="door_link" pos="-.185 -.1 0">
          <joint name="doorjoint" type="hinge" axis="0 0 1" range="-2 0" limited="true"
                 damping="2" armature=".001"/>
          <geom name="door_panel" type="box" pos=".185 0 0" size=".18 .01 .123"
                material="door_panel"/>
          <geom class="lg_visual" type="cylinder" pos="0 0 .07" size=".013 .045"
                material="door_metal"/>
          <geom class="lg_visual" type="cylinder" pos="0 0 -.07" size=".013 .045"
                material="door_metal"/>
          <!-- lever handle: a stem out of the door and a bar pointing away from the hinge -->
          <geom name="handle_stem" type="cylinder" euler="1.5708 0 0" pos=".325 -.06 0"
                size=".012 .05" material="door_metal"/>
          <geom name="handle" type="cylinder" euler="0 1.5708 0" pos=".38 -.11 0"
                size=".016 .07" material="door_metal"/>
        </body>
      </body>
    </body>
    <site name="goal" pos="-.3 .45 .15" size=".02" rgba="0 .8 0 1"/>
  </worldbody>
</mujoco>
