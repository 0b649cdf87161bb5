<!-- peg-insert-side-v2 (upstream sawyer_peg_insertion_side.xml): a 24 cm peg lying along x and a
     box with a 6 x 6 cm hole through it along x, centred 0.13 above the box origin. The goal (box +
     (0.03, 0, 0.13)) lies 7 cm inside the opening face, so success (weighted distance <= 0.07)
     needs the peg head pushed into the hole. -->
<mujoco model="lagea-peg-insert-side">
  <include file="common/base.xml"/>
  <include file="common/gripper.xml"/>
  <worldbody>
    <body name="peg" pos="0 .6 .03">
      <freejoint name="pegjoint"/>
      <geom name="peg" type="box" size=".12 .015 .015" mass=".1" rgba=".3 .85 .3 1"
            friction="1 .1 .002" condim="4"/>
      <site name="pegHead" pos="-.1 0 0" size=".005" rgba=".8 0 0 1"/>
      <site name="pegEnd" pos=".1 0 0" size=".005" rgba=".8 0 0 0"/>
      <site name="pegGrasp" pos=".03 0 .01" size=".005" rgba=".8 0 0 0"/>
    </body>
    <body name="box" pos="-.3 .6 0">
      <geom name="box_bottom" type="box" pos="0 0 .05" size=".1 .1 .05" rgba=".78 .78 .74 1"/>
      <geom name="box_top" type="box" pos="0 0 .18" size=".1 .1 .02" rgba=".78 .78 .74 1"/>
      <geom name="box_right" type="box" pos="0 -.065 .13" size=".1 .035 .03" rgba=".78 .78 .74 1"/>
      <geom name="box_left" type="box" pos="0 .065 .13" size=".1 .035 .03" rgba=".78 .78 .74 1"/>
      <geom class="lg_visual" type="box" pos=".101 0 .13" size=".001 .03 .03" rgba=".8 .1 .1 .6"/>
      <site name="hole" pos=".096 0 .13" size=".005" rgba="0 .8 0 1"/>
    </body>
    <site name="goal" pos="-.27 .6 .13" size=".01" rgba=".8 0 0 0"/>
  </worldbody>
</mujoco>
