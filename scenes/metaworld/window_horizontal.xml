<!-- window-open-v2 and window-close-v2 (upstream sawyer_window_horizontal.xml): a frame standing
     on the table with a fixed pane on the right and a pane on the left that slides along +x on
     `window_slide`, moved by a vertical bar handle. The tasks place body `window` and read the
     sites `handleOpenStart` (2.6 cm left of the bar) and `handleCloseStart` (2.4 cm right of it),
     at the upstream offsets. window-open's goal is 0.24 right of the closed handleOpenStart and
     success needs it within 0.05, so the pane must slide at least 0.19; our slide travels 0.22
     (upstream 0.2). window-close starts at 0.2 and succeeds once the pane is within 0.04 of
     closed. -->
<mujoco model="lagea-window-horizontal">
  <compiler angle="radian"/>
  <include file="common/base.xml"/>
  <include file="common/gripper.xml"/>
  <asset>
    <material name="window_frame" rgba=".45 .3 .28 1"/>
    <material name="window_sash" rgba=".88 .86 .82 1"/>
    <material name="window_glass" rgba=".55 .75 .85 .35"/>
    <material name="window_metal" rgba=".3 .3 .32 1"/>
  </asset>
  <worldbody>
    <body name="window" pos="-.1 .785 .16">
      <!-- the frame: 0.44 wide inside, rails at +-0.166 -->
      <geom name="frame_left" type="box" pos="-.236 0 0" size=".015 .03 .181"
            material="window_frame"/>
      <geom name="frame_right" type="box" pos=".236 0 0" size=".015 .03 .181"
            material="window_frame"/>
      <geom name="frame_bottom" type="box" pos="0 0 -.166" size=".221 .03 .015"
            material="window_frame"/>
      <geom name="frame_top" type="box" pos="0 0 .166" size=".221 .03 .015"
            material="window_frame"/>
      <geom name="frame_base" type="box" pos="0 0 -.192" size=".27 .06 .01"
            material="window_frame"/>
      <!-- the sliding pane, in front of the fixed one; closed it covers x -0.22..-0.004 -->
      <body name="windowb_a">
        <joint name="window_slide" type="slide" axis="1 0 0" range="0 .22" limited="true"
               damping="2" armature=".001"/>
        <geom name="sash_a_right" type="box" pos="-.014 -.013 0" size=".01 .012 .15"
              material="window_sash"/>
        <geom name="sash_a_left" type="box" pos="-.21 -.013 0" size=".01 .012 .15"
              material="window_sash"/>
        <geom name="sash_a_top" type="box" pos="-.112 -.013 .14" size=".088 .012 .01"
              material="window_sash"/>
        <geom name="sash_a_bottom" type="box" pos="-.112 -.013 -.14" size=".088 .012 .01"
              material="window_sash"/>
        <geom class="lg_visual" type="box" pos="-.112 -.013 0" size=".088 .002 .13"
              material="window_glass"/>
        <!-- handle: a vertical bar on two posts, 9.5 cm in front of the pane -->
        <geom name="handle" type="capsule" pos="-.014 -.095 0" size=".008 .045"
              material="window_metal"/>
        <geom name="handle_post_top" type="capsule" euler="1.5708 0 0" pos="-.014 -.06 .045"
              size=".008 .035" material="window_metal"/>
        <geom name="handle_post_bottom" type="capsule" euler="1.5708 0 0" pos="-.014 -.06 -.045"
              size=".008 .035" material="window_metal"/>
        <site name="handleOpenStart" pos="-.04 -.095 0" size=".005" rgba="1 0 0 0"/>
        <site name="handleCloseStart" pos=".01 -.095 0" size=".005" rgba="0 1 0 0"/>
      </body>
      <!-- the fixed pane behind it, on the right -->
      <body name="windowb_b" pos=".112 .013 0">
        <geom name="sash_b_left" type="box" pos="-.098 0 0" size=".01 .012 .15"
              material="window_sash"/>
        <geom name="sash_b_right" type="box" pos=".098 0 0" size=".01 .012 .15"
              material="window_sash"/>
        <geom name="sash_b_top" type="box" pos="0 0 .14" size=".088 .012 .01"
              material="window_sash"/>
        <geom name="sash_b_bottom" type="box" pos="0 0 -.14" size=".088 .012 .01"
              material="window_sash"/>
        <geom class="lg_visual" type="box" pos="0 0 0" size=".088 .002 .13"
              material="window_glass"/>
      </body>
    </body>
    <site name="goal" pos=".1 .785 .16" size=".02" rgba="0 .8 0 1"/>
  </worldbody>
</mujoco>
