<!-- The slider with absurdly strong motors: a full push makes MuJoCo flag bad accelerations. -->
<mujoco model="slider_unstable">
  <option timestep="0.005" gravity="0 0 -9.81"/>
  <visual><global offwidth="64" offheight="64"/><quality shadowsize="0" offsamples="0"/></visual>
  <worldbody>
    <light pos="0 0 2" dir="0 0 -1"/>
    <geom name="floor" type="plane" size="0.5 0.5 0.01" rgba="0.8 0.8 0.8 1"/>
    <body name="pointer" pos="0 0 0.03">
      <joint name="slide_x" type="slide" axis="1 0 0" damping="10"/>
      <joint name="slide_y" type="slide" axis="0 1 0" damping="10"/>
      <geom type="sphere" size="0.03" mass="1" rgba="0.9 0.2 0.1 1" contype="0" conaffinity="0"/>
    </body>
    <site name="goal" pos="0.1 0.1 0.03" size="0.02" rgba="0.1 0.8 0.1 1"/>
    <camera name="overhead" pos="0 0 1.2" xyaxes="1 0 0 0 1 0"/>
    <camera name="side" pos="0 -1 0.4" xyaxes="1 0 0 0 0.4 0.9"/>
  </worldbody>
  <actuator>
    <motor name="push_x" joint="slide_x" gear="1e13"/>
    <motor name="push_y" joint="slide_y" gear="1e13"/>
  </actuator>
</mujoco>
