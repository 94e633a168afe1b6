<!-- The LWR IV with its gripper and nothing else: the controller's inverse kinematics runs its
     forward kinematics and Jacobians on this model instead of the whole scene, whose every body,
     geom and site (the pouring scene's 30 water beads and vessel walls among them) each call
     would otherwise recompute. The robot is the scenes' own include at the same place, so its
     numbers are the scenes' to the bit (sim/control/arm_kinematics checks this on every scene
     and uses the scene itself where they differ). -->
<mujoco model="octamp_lwr4_kinematics">
  <compiler angle="radian" autolimits="true"/>
  <include file="../common/defaults.xml"/>
  <include file="../common/assets.xml"/>
  <worldbody>
    <include file="lwr4_arm.xml"/>
  </worldbody>
  <include file="lwr4_actuators.xml"/>
</mujoco>
