<!-- Shared by every lagea Meta-World scene: physics options, light visuals, table, lights and the
     six Meta-World cameras with the upstream names and poses. Primitives only, so an 84-128 px
     frame renders in about a millisecond on a CPU rasteriser. -->
<mujocoinclude>
  <!-- the upstream camera eulers (and hinge ranges) are radians; MuJoCo's default is degrees -->
  <compiler angle="radian"/>
  <option timestep="0.0025" iterations="50" tolerance="1e-10" solver="Newton" jacobian="dense"
          cone="elliptic"/>
  <visual>
    <global offwidth="128" offheight="128"/>
    <quality shadowsize="0" offsamples="0"/>
    <headlight ambient="0.45 0.45 0.45" diffuse="0.5 0.5 0.5"/>
    <map znear="0.01"/>
  </visual>
  <asset>
    <texture type="skybox" builtin="flat" rgb1=".5 .5 .48" rgb2=".5 .5 .48" width="8" height="8"/>
    <material name="lg_table" rgba=".62 .48 .33 1"/>
    <material name="lg_floor" rgba=".35 .36 .38 1"/>
    <material name="lg_wall" rgba=".55 .57 .6 1"/>
    <material name="lg_dark" rgba=".18 .18 .2 1"/>
  </asset>
  <default>
    <default class="lg_visual">
      <geom contype="0" conaffinity="0" group="1"/>
    </default>
  </default>
  <worldbody>
    <light directional="true" diffuse=".35 .35 .35" specular=".1 .1 .1" pos="1 -1 1" dir="-1 1 -1"
           castshadow="false"/>
    <light directional="true" diffuse=".25 .25 .25" specular=".1 .1 .1" pos="-1 -1 1" dir="1 1 -1"
           castshadow="false"/>
    <geom name="floor" type="plane" size="3 3 .1" pos="0 0 -.9" material="lg_floor"/>
    <!-- table top surface at z = 0, centred at y = 0.6 as upstream -->
    <body name="tablelink" pos="0 .6 0">
      <geom name="tabletop" type="box" size=".7 .4 .027" pos="0 0 -.027" material="lg_table"
            friction="1 .005 .0001"/>
      <geom class="lg_visual" type="box" size=".04 .04 .42" pos=".62 .34 -.47" material="lg_dark"/>
      <geom class="lg_visual" type="box" size=".04 .04 .42" pos="-.62 .34 -.47" material="lg_dark"/>
      <geom class="lg_visual" type="box" size=".04 .04 .42" pos=".62 -.34 -.47" material="lg_dark"/>
      <geom class="lg_visual" type="box" size=".04 .04 .42" pos="-.62 -.34 -.47" material="lg_dark"/>
    </body>
    <!-- low rim around the table so nothing slides off (upstream: RetainingWall) -->
    <body name="RetainingWall" pos="0 .6 .03">
      <geom type="box" size=".7 .01 .03" pos="0 -.39 0" material="lg_wall"/>
      <geom type="box" size=".7 .01 .03" pos="0 .39 0" material="lg_wall"/>
      <geom type="box" size=".01 .38 .03" pos="-.69 0 0" material="lg_wall"/>
      <geom type="box" size=".01 .38 .03" pos=".69 0 0" material="lg_wall"/>
    </body>
    <camera name="topview" pos="0 .5 1.5"/>
    <camera name="corner" mode="fixed" pos="-1.1 -.4 .6" xyaxes="-1 1 0 -.2 -.2 -1" fovy="45"/>
    <camera name="corner2" mode="fixed" pos="1.3 -.2 1.1" euler="3.9 2.3 .6" fovy="60"/>
    <camera name="corner3" mode="fixed" pos=".9 0 1.5" euler="3.5 2.7 1" fovy="45"/>
  </worldbody>
</mujocoinclude>
