<!-- push-v2: push the puck to a marker on the table (upstream sawyer_push_v2.xml). -->
<mujoco model="lagea-push">
  <include file="common/base.xml"/>
  <include file="common/gripper.xml"/>
  <worldbody>
    <include file="common/puck.xml"/>
    <site name="goal" pos=".1 .8 .02" size=".02" rgba="0 .8 0 1"/>
  </worldbody>
</mujoco>
