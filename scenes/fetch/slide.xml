<!-- FetchSlide: strike a low-friction puck so that it slides to a goal beyond the arm's reach on a
     long table (upstream slide.xml); fingers blocked. -->
<mujoco model="lagea-fetch-slide">
  <include file="common/base.xml"/>
  <include file="common/robot.xml"/>
  <worldbody>
    <geom name="floor0" pos="1 0.75 0" size="1.05 0.7 1" type="plane" material="lg_floor"/>
    <body name="floor0" pos="1 0.75 0">
      <site name="target0" pos="0 0 0.5" size="0.02" rgba="0.1 0.8 0.2 1"/>
    </body>
    <body name="table0" pos="1.32441906 0.75018422 0.2">
      <geom size="0.625 0.45 0.2" type="box" condim="3" name="table0" material="lg_table"
            mass="2000" friction="0.1 0.005 0.0001"/>
    </body>
    <body name="object0" pos="0.025 0.025 0.02">
      <joint name="object0:joint" type="free" damping="0.01"/>
      <geom size="0.025 0.02" type="cylinder" condim="3" name="object0" material="lg_object"
            friction="0.1 0.005 0.0001" mass="2"/>
      <site name="object0" pos="0 0 0" size="0.02" rgba="1 0 0 0"/>
    </body>
  </worldbody>
</mujoco>
