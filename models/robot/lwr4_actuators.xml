<!-- Actuators of the arm and gripper, included at a scene's top level. The arm joints take
     torques (gear 1, limits from the LWR IV data sheet); the fingers are position servos whose
     force limit is the grip force, so a closed grasp squeezes with a known, bounded force. -->
<mujoco>
  <actuator>
    <motor name="lwr_a1" joint="lwr_a1" ctrllimited="true" ctrlrange="-176 176"/>
    <motor name="lwr_a2" joint="lwr_a2" ctrllimited="true" ctrlrange="-176 176"/>
    <motor name="lwr_a3" joint="lwr_a3" ctrllimited="true" ctrlrange="-100 100"/>
    <motor name="lwr_a4" joint="lwr_a4" ctrllimited="true" ctrlrange="-100 100"/>
    <motor name="lwr_a5" joint="lwr_a5" ctrllimited="true" ctrlrange="-100 100"/>
    <motor name="lwr_a6" joint="lwr_a6" ctrllimited="true" ctrlrange="-30 30"/>
    <motor name="lwr_a7" joint="lwr_a7" ctrllimited="true" ctrlrange="-30 30"/>
    <position name="finger_l" joint="finger_l" kp="800" ctrllimited="true" ctrlrange="-0.01 0.055"
              forcelimited="true" forcerange="-20 20"/>
    <position name="finger_r" joint="finger_r" kp="800" ctrllimited="true" ctrlrange="-0.01 0.055"
              forcelimited="true" forcerange="-20 20"/>
  </actuator>
</mujoco>
