<!-- octamp variant pouring-third-cup, written by scripts/gen_variants.py (edit the script, not this
     file): the pouring scene with a third cup, blueC, the size of the other two, on tablem. -->
<mujoco model="octamp_pouring_third_cup">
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
    <include file="../common/table.xml"/>
    <include file="../robot/lwr4_arm.xml"/>
    <body name="bottle" pos="0.55 0.18 0.7001">
      <freejoint name="bottle"/>
      <include file="../objects/bottle_geoms.xml"/>
    </body>
    <!-- covering the bottle as the realiser and the teacher cover it: upside down, its floor
         resting on the bottle's mouth (z = 0.7001 + 0.200 + 0.006), the neck inside it -->
    <body name="redC" pos="0.55 0.18 0.9062" quat="0 1 0 0">
      <freejoint name="redC"/>
      <include file="../objects/redC_geoms.xml"/>
    </body>
    <body name="whiteC" pos="0.55 -0.18 0.7001">
      <freejoint name="whiteC"/>
      <include file="../objects/whiteC_geoms.xml"/>
    </body>
    <body name="blueC" pos="0.55 0 0.7001">
      <freejoint name="blueC"/>
      <geom name="blueC_visual" class="visual" type="mesh" mesh="cup" rgba="0.2 0.35 0.85 1"/>
      <geom name="blueC_bottom" class="object" group="3" type="box" size="0.02566 0.02566 0.00300" pos="0 0 0.00300" density="600" rgba="0.2 0.35 0.85 1"/>
      <geom name="blueC_rim" class="container_rim" type="box" size="0.02566 0.02566 0.00150" pos="0 0 0.08850" density="600"/>
      <geom name="blueC_wall0" class="container_wall" type="box" size="0.00250 0.00991 0.04350" pos="0.034500 0.000000 0.04650" quat="1.00000000 0 0 0.00000000" density="600" rgba="0.2 0.35 0.85 1"/>
      <geom name="blueC_wall1" class="container_wall" type="box" size="0.00250 0.00991 0.04350" pos="0.029878 0.017250 0.04650" quat="0.96592583 0 0 0.25881905" density="600" rgba="0.2 0.35 0.85 1"/>
      <geom name="blueC_wall2" class="container_wall" type="box" size="0.00250 0.00991 0.04350" pos="0.017250 0.029878 0.04650" quat="0.86602540 0 0 0.50000000" density="600" rgba="0.2 0.35 0.85 1"/>
      <geom name="blueC_wall3" class="container_wall" type="box" size="0.00250 0.00991 0.04350" pos="0.000000 0.034500 0.04650" quat="0.70710678 0 0 0.70710678" density="600" rgba="0.2 0.35 0.85 1"/>
      <geom name="blueC_wall4" class="container_wall" type="box" size="0.00250 0.00991 0.04350" pos="-0.017250 0.029878 0.04650" quat="0.50000000 0 0 0.86602540" density="600" rgba="0.2 0.35 0.85 1"/>
      <geom name="blueC_wall5" class="container_wall" type="box" size="0.00250 0.00991 0.04350" pos="-0.029878 0.017250 0.04650" quat="0.25881905 0 0 0.96592583" density="600" rgba="0.2 0.35 0.85 1"/>
      <geom name="blueC_wall6" class="container_wall" type="box" size="0.00250 0.00991 0.04350" pos="-0.034500 0.000000 0.04650" quat="0.00000000 0 0 1.00000000" density="600" rgba="0.2 0.35 0.85 1"/>
      <geom name="blueC_wall7" class="container_wall" type="box" size="0.00250 0.00991 0.04350" pos="-0.029878 -0.017250 0.04650" quat="-0.25881905 0 0 0.96592583" density="600" rgba="0.2 0.35 0.85 1"/>
      <geom name="blueC_wall8" class="container_wall" type="box" size="0.00250 0.00991 0.04350" pos="-0.017250 -0.029878 0.04650" quat="-0.50000000 0 0 0.86602540" density="600" rgba="0.2 0.35 0.85 1"/>
      <geom name="blueC_wall9" class="container_wall" type="box" size="0.00250 0.00991 0.04350" pos="-0.000000 -0.034500 0.04650" quat="-0.70710678 0 0 0.70710678" density="600" rgba="0.2 0.35 0.85 1"/>
      <geom name="blueC_wall10" class="container_wall" type="box" size="0.00250 0.00991 0.04350" pos="0.017250 -0.029878 0.04650" quat="-0.86602540 0 0 0.50000000" density="600" rgba="0.2 0.35 0.85 1"/>
      <geom name="blueC_wall11" class="container_wall" type="box" size="0.00250 0.00991 0.04350" pos="0.029878 -0.017250 0.04650" quat="-0.96592583 0 0 0.25881905" density="600" rgba="0.2 0.35 0.85 1"/>
    </body>
    <include file="../objects/water.xml"/>
  </worldbody>
  <include file="../robot/lwr4_actuators.xml"/>
  <include file="../robot/lwr4_self_contact.xml"/>
</mujoco>
