<!-- FetchReach: move the gripper to a goal in the air (upstream reach.xml: no object). -->
<mujoco model="lagea-fetch-reach">
  <include file="common/base.xml"/>
  <include file="common/robot.xml"/>
  <worldbody>
    <geom name="floor0" pos="0.8 0.75 0" size="0.85 0.7 1" type="plane" material="lg_floor"/>
    <body name="floor0" pos="0.8 0.75 0">
      <site name="target0" pos="0 0 0.5" size="0.02" rgba="0.1 0.8 0.2 1"/>
    </body>
    <body name="table0" pos="1.3 0.75 0.2">
      <geom size="0.25 0.35 0.2" type="box" mass="2000" material="lg_table"/>
    </body>
  </worldbody>
</mujoco>
