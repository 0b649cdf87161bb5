<!-- drawer-open-v2 and drawer-close-v2 (upstream sawyer_drawer.xml): a cabinet on the table with
     one drawer on a slide joint and a bar handle at its front. The tasks place body `drawer` and
     read the handle as body `drawer_link` + (0, -0.16, 0), where our bar is centred (upstream puts
     it 1 cm behind that point). drawer-open's goal lies 0.19 in front of the closed handle and
     success needs it within 0.03, so the drawer must come out at least 0.16; our slide travels 0.2
     (upstream 0.16, which leaves success only at its end stop). drawer-close starts 0.15 out and
     succeeds once the drawer is back within about 0.03 of closed. -->
<mujoco model="lagea-drawer">
  <compiler angle="radian"/>
  <include file="common/base.xml"/>
  <include file="common/gripper.xml"/>
  <asset>
    <material name="drawer_case" rgba=".36 .55 .4 1"/>
    <material name="drawer_box" rgba=".72 .66 .5 1"/>
    <material name="drawer_metal" rgba=".85 .85 .82 1"/>
  </asset>
  <worldbody>
    <body name="drawer" pos="0 .9 0">
      <!-- the case: open at the front (y = -0.1), 0.168 tall -->
      <body name="drawercase_link" pos="0 0 .084">
        <geom name="case_left" type="box" pos="-.11 .003 0" size=".008 .103 .084"
              material="drawer_case"/>
        <geom name="case_right" type="box" pos=".11 .003 0" size=".008 .103 .084"
              material="drawer_case"/>
        <geom name="case_back" type="box" pos="0 .098 -.008" size=".102 .008 .076"
              material="drawer_case"/>
        <geom name="case_bottom" type="box" pos="0 -.002 -.07" size=".102 .092 .014"
              material="drawer_case"/>
        <geom name="case_top" type="box" pos="0 .003 .076" size=".102 .103 .008"
              material="drawer_case"/>
        <!-- the drawer: a 0.19 deep open box; its origin is 1 cm behind the case front -->
        <body name="drawer_link" pos="0 -.01 .006">
          <joint name="goal_slidey" type="slide" axis="0 1 0" range="-.2 0" limited="true"
                 damping="2" armature=".001"/>
          <geom name="drawer_front" type="box" pos="0 -.082 .008" size=".1 .008 .052"
                mass=".08" material="drawer_box"/>
          <geom name="drawer_back" type="box" pos="0 .092 .008" size=".1 .008 .052" mass=".06"
                material="drawer_box"/>
          <geom name="drawer_left" type="box" pos="-.092 .005 .008" size=".008 .079 .052"
                mass=".06" material="drawer_box"/>
          <geom name="drawer_right" type="box" pos=".092 .005 .008" size=".008 .079 .052"
                mass=".06" material="drawer_box"/>
          <geom name="drawer_bottom" type="box" pos="0 .005 -.052" size=".1 .095 .008" mass=".06"
                material="drawer_box"/>
          <!-- handle: a bar along x on two posts, 6 cm clear of the front so fingers fit behind -->
          <geom name="objGeom" type="capsule" euler="0 1.5708 0" pos="0 -.16 0" size=".009 .05"
                mass=".03" material="drawer_metal"/>
          <geom name="handle_post_left" type="capsule" euler="1.5708 0 0" pos="-.05 -.125 0"
                size=".008 .035" mass=".01" material="drawer_metal"/>
          <geom name="handle_post_right" type="capsule" euler="1.5708 0 0" pos=".05 -.125 0"
                size=".008 .035" mass=".01" material="drawer_metal"/>
        </body>
      </body>
    </body>
    <site name="goal" pos="0 .54 .09" size=".02" rgba="0 .8 0 1"/>
  </worldbody>
</mujoco>
