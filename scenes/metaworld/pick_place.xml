<!-- pick-place-v2: lift the puck to a marker in the air (upstream sawyer_pick_place_v2.xml). -->
<mujoco model="lagea-pick_place">
  <include file="common/base.xml"/>
  <include file="common/gripper.xml"/>
  <worldbody>
    <include file="common/puck.xml"/>
    <site name="goal" pos=".1 .8 .2" size=".02" rgba="0 0 .8 1"/>
  </worldbody>
</mujoco>
