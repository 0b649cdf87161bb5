<!-- reach-v2: a puck on the table and a goal marker in the air (upstream sawyer_reach_v2.xml). -->
<mujoco model="lagea-reach">
  <include file="common/base.xml"/>
  <include file="common/gripper.xml"/>
  <worldbody>
    <include file="common/puck.xml"/>
    <site name="goal" pos="-.1 .8 .2" size=".02" rgba=".8 0 0 1"/>
  </worldbody>
</mujoco>
