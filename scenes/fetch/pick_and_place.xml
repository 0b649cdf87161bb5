<!-- FetchPickAndPlace: carry the block to a goal on or above the table (upstream pick_and_place.xml);
     position-driven fingers. -->
<mujoco model="lagea-fetch-pick-and-place">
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
    <body name="object0" pos="0.025 0.025 0.025">
      <joint name="object0:joint" type="free" damping="0.01"/>
      <geom size="0.025 0.025 0.025" type="box" condim="3" name="object0" material="lg_object"
            mass="2"/>
      <site name="object0" pos="0 0 0" size="0.02" rgba="1 0 0 0"/>
    </body>
  </worldbody>
  <actuator>
    <position ctrllimited="true" ctrlrange="0 0.2" joint="robot0:l_gripper_finger_joint" kp="30000"
              name="robot0:l_gripper_finger_joint"/>
    <position ctrllimited="true" ctrlrange="0 0.2" joint="robot0:r_gripper_finger_joint" kp="30000"
              name="robot0:r_gripper_finger_joint"/>
  </actuator>
</mujoco>
