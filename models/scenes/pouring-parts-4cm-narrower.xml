<!-- octamp variant pouring-parts-4cm-narrower, written by scripts/gen_variants.py (edit the script, not this
     file): the pouring scene with defaults.xml and table-parts-4cm-narrower.xml from models/common/. -->
<mujoco model="octamp_pouring_parts_4cm_narrower">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.005" integrator="Euler" solver="Newton" iterations="30" tolerance="1e-8"
          cone="elliptic" impratio="5"/>
  <size nconmax="400" njmax="1000"/>
  <!-- a dimmer, matt headlight: at MuJoCo's default the top view of the table washes out -->
  <visual><global offwidth="1280" offheight="960"/><quality shadowsize="4096"/>
    <headlight ambient="0.15 0.15 0.15" diffuse="0.12 0.12 0.12" specular="0.05 0.05 0.05"/></visual>
  <include file="../common/defaults.xml"/>
  <include file="../common/assets.xml"/>
  <worldbody>
    <include file="../common/world.xml"/>
    <include file="../common/table-parts-4cm-narrower.xml"/>
    <include file="../robot/lwr4_arm.xml"/>
    <body name="bottle" pos="0.55 0.140 0.7001">
      <freejoint name="bottle"/>
      <include file="../objects/bottle_geoms.xml"/>
    </body>
    <!-- covering the bottle as the realiser and the teacher cover it: upside down, its floor
         resting on the bottle's mouth (z = 0.7001 + 0.200 + 0.006), the neck inside it -->
    <body name="redC" pos="0.55 0.140 0.9062" quat="0 1 0 0">
      <freejoint name="redC"/>
      <include file="../objects/redC_geoms.xml"/>
    </body>
    <body name="whiteC" pos="0.55 -0.140 0.7001">
      <freejoint name="whiteC"/>
      <include file="../objects/whiteC_geoms.xml"/>
    </body>
    <include file="../objects/water.xml"/>
  </worldbody>
  <include file="../robot/lwr4_actuators.xml"/>
  <include file="../robot/lwr4_self_contact.xml"/>
</mujoco>
