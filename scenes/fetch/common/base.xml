<!-- Shared by every lagea Fetch scene: Fetch's physics step, light visuals, floor, light and the
     goal marker `target0` (a site of body `floor0`, as upstream). Primitives only, so an 84-128 px
     frame renders in about a millisecond on a CPU rasteriser. -->
<mujocoinclude>
  <compiler angle="radian"/>
  <option timestep="0.002">
    <flag warmstart="enable"/>
  </option>
  <visual>
    <global offwidth="128" offheight="128"/>
    <quality shadowsize="0" offsamples="0"/>
    <headlight ambient="0.4 0.4 0.4" diffuse="0.5 0.5 0.5"/>
    <map znear="0.01"/>
  </visual>
  <asset>
    <texture type="skybox" builtin="flat" rgb1=".55 .6 .58" rgb2=".55 .6 .58" width="8" height="8"/>
    <material name="lg_floor" rgba=".3 .32 .34 1"/>
    <material name="lg_table" rgba=".82 .8 .76 1"/>
    <material name="lg_object" rgba=".85 .2 .1 1"/>
  </asset>
  <worldbody>
    <light directional="true" ambient=".2 .2 .2" diffuse=".6 .6 .6" specular=".2 .2 .2" pos="0 0 4"
           dir="0 0 -1" castshadow="false"/>
  </worldbody>
</mujocoinclude>
