<!-- octamp variant stacking-unequal-boxes, written by scripts/gen_variants.py (edit the script, not this
     file): the stacking scene with these boxes (half sizes in m, mass at the paper's density):
     whiteB 0.0200, blueB 0.0250, greenB 0.0312. -->
<mujoco model="octamp_stacking_unequal_boxes">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.005" integrator="Euler" solver="Newton" iterations="30" tolerance="1e-8"
          cone="elliptic" impratio="5"/>
  <size nconmax="200" njmax="800"/>
  <visual><global offwidth="1280" offheight="960"/><quality shadowsize="4096"/>
    <headlight ambient="0.15 0.15 0.15" diffuse="0.12 0.12 0.12" specular="0.05 0.05 0.05"/></visual>
  <include file="../common/defaults.xml"/>
  <include file="../common/assets.xml"/>
  <worldbody>
    <include file="../common/world.xml"/>
    <include file="../common/table.xml"/>
    <include file="../robot/lwr4_arm.xml"/>
    <body name="whiteB" pos="0.55 0.18 0.7201">
      <freejoint name="whiteB"/>
      <geom name="whiteB" class="object" type="box" size="0.02000 0.02000 0.02000" mass="0.0512" rgba="0.95 0.95 0.95 1"/>
    </body>
    <body name="blueB" pos="0.55 0.0 0.7251">
      <freejoint name="blueB"/>
      <geom name="blueB" class="object" type="box" size="0.02500 0.02500 0.02500" mass="0.1000" rgba="0.15 0.3 0.9 1"/>
    </body>
    <body name="greenB" pos="0.55 -0.18 0.7313">
      <freejoint name="greenB"/>
      <geom name="greenB" class="object" type="box" size="0.03125 0.03125 0.03125" mass="0.1953" rgba="0.15 0.75 0.25 1"/>
    </body>
  </worldbody>
  <include file="../robot/lwr4_actuators.xml"/>
  <include file="../robot/lwr4_self_contact.xml"/>
</mujoco>
