<!-- Self-collision of the arm, included at a scene's top level. Arm links and gripper test each
     other (defaults.xml: groups 2 and 4); MuJoCo filters parent-child pairs itself, but not the
     base and link 1, because the base is welded to the world and MuJoCo's parent filter skips
     bodies welded to the world. Their geoms overlap at the A1 bearing in every posture, so the pair
     is excluded here. With the capsules of lwr4_arm.xml the first self-contact in a sweep of A6
     alone comes at |A6| = 105 deg (the flange reaching back to link 5). -->
<mujoco>
  <contact>
    <exclude body1="lwr_base" body2="lwr_link1"/>
  </contact>
</mujoco>
