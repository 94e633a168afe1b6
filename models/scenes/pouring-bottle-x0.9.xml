<!-- octamp variant pouring-bottle-x0.9, written by scripts/gen_variants.py (edit the script, not this
     file): the pouring scene with the cups' radius and height x1.0 and the bottle's height
     x0.9 (walls, floors, the bottle's neck and mouth as the paper's). -->
<mujoco model="octamp_pouring_bottle_x0_9">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.005" integrator="Euler" solver="Newton" iterations="30" tolerance="1e-8"
          cone="elliptic" impratio="5"/>
  <size nconmax="400" njmax="1000"/>
  <!-- a dimmer, matt headlight: at MuJoCo's default the top view of the table washes out -->
  <visual><global offwidth="1280" offheight="960"/><quality shadowsize="4096"/>
    <headlight ambient="0.15 0.15 0.15" diffuse="0.12 0.12 0.12" specular="0.05 0.05 0.05"/></visual>
  <include file="../common/defaults.xml"/>
  <include file="../common/assets.xml"/>
  <asset>
    <mesh name="cup_pouring-bottle-x0.9" file="../meshes/cup.stl" scale="1.0 1.0 1.0"/>
    <mesh name="bottle_pouring-bottle-x0.9" file="../meshes/bottle.stl" scale="1 1 0.9"/>
  </asset>
  <worldbody>
    <include file="../common/world.xml"/>
    <include file="../common/table.xml"/>
    <include file="../robot/lwr4_arm.xml"/>
    <body name="bottle" pos="0.55 0.18 0.7001">
      <freejoint name="bottle"/>
      <geom name="bottle_visual" class="visual" type="mesh" mesh="bottle_pouring-bottle-x0.9" rgba="0.55 0.8 0.6 0.6"/>
      <geom name="bottle_bottom" class="object" group="3" type="box" size="0.02778 0.02778 0.00300" pos="0 0 0.00300" density="450" rgba="0.55 0.8 0.6 0.6"/>
      <geom name="bottle_rim" class="container_rim" type="box" size="0.01718 0.01718 0.00150" pos="0 0 0.17850" density="450"/>
      <geom name="bottle_wall0" class="container_wall" type="box" size="0.00250 0.01072 0.06350" pos="0.037500 0.000000 0.06650" quat="1.00000000 0 0 0.00000000" density="450" rgba="0.55 0.8 0.6 0.6"/>
      <geom name="bottle_wall1" class="container_wall" type="box" size="0.00250 0.01072 0.06350" pos="0.032476 0.018750 0.06650" quat="0.96592583 0 0 0.25881905" density="450" rgba="0.55 0.8 0.6 0.6"/>
      <geom name="bottle_wall2" class="container_wall" type="box" size="0.00250 0.01072 0.06350" pos="0.018750 0.032476 0.06650" quat="0.86602540 0 0 0.50000000" density="450" rgba="0.55 0.8 0.6 0.6"/>
      <geom name="bottle_wall3" class="container_wall" type="box" size="0.00250 0.01072 0.06350" pos="0.000000 0.037500 0.06650" quat="0.70710678 0 0 0.70710678" density="450" rgba="0.55 0.8 0.6 0.6"/>
      <geom name="bottle_wall4" class="container_wall" type="box" size="0.00250 0.01072 0.06350" pos="-0.018750 0.032476 0.06650" quat="0.50000000 0 0 0.86602540" density="450" rgba="0.55 0.8 0.6 0.6"/>
      <geom name="bottle_wall5" class="container_wall" type="box" size="0.00250 0.01072 0.06350" pos="-0.032476 0.018750 0.06650" quat="0.25881905 0 0 0.96592583" density="450" rgba="0.55 0.8 0.6 0.6"/>
      <geom name="bottle_wall6" class="container_wall" type="box" size="0.00250 0.01072 0.06350" pos="-0.037500 0.000000 0.06650" quat="0.00000000 0 0 1.00000000" density="450" rgba="0.55 0.8 0.6 0.6"/>
      <geom name="bottle_wall7" class="container_wall" type="box" size="0.00250 0.01072 0.06350" pos="-0.032476 -0.018750 0.06650" quat="-0.25881905 0 0 0.96592583" density="450" rgba="0.55 0.8 0.6 0.6"/>
      <geom name="bottle_wall8" class="container_wall" type="box" size="0.00250 0.01072 0.06350" pos="-0.018750 -0.032476 0.06650" quat="-0.50000000 0 0 0.86602540" density="450" rgba="0.55 0.8 0.6 0.6"/>
      <geom name="bottle_wall9" class="container_wall" type="box" size="0.00250 0.01072 0.06350" pos="-0.000000 -0.037500 0.06650" quat="-0.70710678 0 0 0.70710678" density="450" rgba="0.55 0.8 0.6 0.6"/>
      <geom name="bottle_wall10" class="container_wall" type="box" size="0.00250 0.01072 0.06350" pos="0.018750 -0.032476 0.06650" quat="-0.86602540 0 0 0.50000000" density="450" rgba="0.55 0.8 0.6 0.6"/>
      <geom name="bottle_wall11" class="container_wall" type="box" size="0.00250 0.01072 0.06350" pos="0.032476 -0.018750 0.06650" quat="-0.96592583 0 0 0.25881905" density="450" rgba="0.55 0.8 0.6 0.6"/>
      <geom name="bottle_neck0" class="container_wall" type="box" size="0.00250 0.00901 0.02610" pos="0.029895 0.000000 0.15378" quat="0.98940040 0.00000000 -0.14521314 0.00000000" density="450" rgba="0.55 0.8 0.6 0.6"/>
      <geom name="bottle_neck1" class="container_wall" type="box" size="0.00250 0.00901 0.02610" pos="0.025889 0.014947 0.15378" quat="0.95568739 0.03758393 -0.14026513 0.25607567" density="450" rgba="0.55 0.8 0.6 0.6"/>
      <geom name="bottle_neck2" class="container_wall" type="box" size="0.00250 0.00901 0.02610" pos="0.014947 0.025889 0.15378" quat="0.85684588 0.07260657 -0.12575827 0.49470020" density="450" rgba="0.55 0.8 0.6 0.6"/>
      <geom name="bottle_neck3" class="container_wall" type="box" size="0.00250 0.00901 0.02610" pos="0.000000 0.029895 0.15378" quat="0.69961173 0.10268120 -0.10268120 0.69961173" density="450" rgba="0.55 0.8 0.6 0.6"/>
      <geom name="bottle_neck4" class="container_wall" type="box" size="0.00250 0.00901 0.02610" pos="-0.014947 0.025889 0.15378" quat="0.49470020 0.12575827 -0.07260657 0.85684588" density="450" rgba="0.55 0.8 0.6 0.6"/>
      <geom name="bottle_neck5" class="container_wall" type="box" size="0.00250 0.00901 0.02610" pos="-0.025889 0.014947 0.15378" quat="0.25607567 0.14026513 -0.03758393 0.95568739" density="450" rgba="0.55 0.8 0.6 0.6"/>
      <geom name="bottle_neck6" class="container_wall" type="box" size="0.00250 0.00901 0.02610" pos="-0.029895 0.000000 0.15378" quat="0.00000000 0.14521314 -0.00000000 0.98940040" density="450" rgba="0.55 0.8 0.6 0.6"/>
      <geom name="bottle_neck7" class="container_wall" type="box" size="0.00250 0.00901 0.02610" pos="-0.025889 -0.014947 0.15378" quat="-0.25607567 0.14026513 0.03758393 0.95568739" density="450" rgba="0.55 0.8 0.6 0.6"/>
      <geom name="bottle_neck8" class="container_wall" type="box" size="0.00250 0.00901 0.02610" pos="-0.014947 -0.025889 0.15378" quat="-0.49470020 0.12575827 0.07260657 0.85684588" density="450" rgba="0.55 0.8 0.6 0.6"/>
      <geom name="bottle_neck9" class="container_wall" type="box" size="0.00250 0.00901 0.02610" pos="-0.000000 -0.029895 0.15378" quat="-0.69961173 0.10268120 0.10268120 0.69961173" density="450" rgba="0.55 0.8 0.6 0.6"/>
      <geom name="bottle_neck10" class="container_wall" type="box" size="0.00250 0.00901 0.02610" pos="0.014947 -0.025889 0.15378" quat="-0.85684588 0.07260657 0.12575827 0.49470020" density="450" rgba="0.55 0.8 0.6 0.6"/>
      <geom name="bottle_neck11" class="container_wall" type="box" size="0.00250 0.00901 0.02610" pos="0.025889 -0.014947 0.15378" quat="-0.95568739 0.03758393 0.14026513 0.25607567" density="450" rgba="0.55 0.8 0.6 0.6"/>
    </body>
    <!-- covering the bottle as the realiser and the teacher cover it: upside down, its floor
         resting on the bottle's mouth (z = 0.7001 + 0.200 + 0.006), the neck inside it -->
    <body name="redC" pos="0.55 0.18 0.8861" quat="0 1 0 0">
      <freejoint name="redC"/>
      <geom name="redC_visual" class="visual" type="mesh" mesh="cup_pouring-bottle-x0.9" rgba="0.85 0.12 0.1 1"/>
      <geom name="redC_bottom" class="object" group="3" type="box" size="0.02566 0.02566 0.00300" pos="0 0 0.00300" density="600" rgba="0.85 0.12 0.1 1"/>
      <geom name="redC_rim" class="container_rim" type="box" size="0.02566 0.02566 0.00150" pos="0 0 0.08850" density="600"/>
      <geom name="redC_wall0" class="container_wall" type="box" size="0.00250 0.00991 0.04350" pos="0.034500 0.000000 0.04650" quat="1.00000000 0 0 0.00000000" density="600" rgba="0.85 0.12 0.1 1"/>
      <geom name="redC_wall1" class="container_wall" type="box" size="0.00250 0.00991 0.04350" pos="0.029878 0.017250 0.04650" quat="0.96592583 0 0 0.25881905" density="600" rgba="0.85 0.12 0.1 1"/>
      <geom name="redC_wall2" class="container_wall" type="box" size="0.00250 0.00991 0.04350" pos="0.017250 0.029878 0.04650" quat="0.86602540 0 0 0.50000000" density="600" rgba="0.85 0.12 0.1 1"/>
      <geom name="redC_wall3" class="container_wall" type="box" size="0.00250 0.00991 0.04350" pos="0.000000 0.034500 0.04650" quat="0.70710678 0 0 0.70710678" density="600" rgba="0.85 0.12 0.1 1"/>
      <geom name="redC_wall4" class="container_wall" type="box" size="0.00250 0.00991 0.04350" pos="-0.017250 0.029878 0.04650" quat="0.50000000 0 0 0.86602540" density="600" rgba="0.85 0.12 0.1 1"/>
      <geom name="redC_wall5" class="container_wall" type="box" size="0.00250 0.00991 0.04350" pos="-0.029878 0.017250 0.04650" quat="0.25881905 0 0 0.96592583" density="600" rgba="0.85 0.12 0.1 1"/>
      <geom name="redC_wall6" class="container_wall" type="box" size="0.00250 0.00991 0.04350" pos="-0.034500 0.000000 0.04650" quat="0.00000000 0 0 1.00000000" density="600" rgba="0.85 0.12 0.1 1"/>
      <geom name="redC_wall7" class="container_wall" type="box" size="0.00250 0.00991 0.04350" pos="-0.029878 -0.017250 0.04650" quat="-0.25881905 0 0 0.96592583" density="600" rgba="0.85 0.12 0.1 1"/>
      <geom name="redC_wall8" class="container_wall" type="box" size="0.00250 0.00991 0.04350" pos="-0.017250 -0.029878 0.04650" quat="-0.50000000 0 0 0.86602540" density="600" rgba="0.85 0.12 0.1 1"/>
      <geom name="redC_wall9" class="container_wall" type="box" size="0.00250 0.00991 0.04350" pos="-0.000000 -0.034500 0.04650" quat="-0.70710678 0 0 0.70710678" density="600" rgba="0.85 0.12 0.1 1"/>
      <geom name="redC_wall10" class="container_wall" type="box" size="0.00250 0.00991 0.04350" pos="0.017250 -0.029878 0.04650" quat="-0.86602540 0 0 0.50000000" density="600" rgba="0.85 0.12 0.1 1"/>
      <geom name="redC_wall11" class="container_wall" type="box" size="0.00250 0.00991 0.04350" pos="0.029878 -0.017250 0.04650" quat="-0.96592583 0 0 0.25881905" density="600" rgba="0.85 0.12 0.1 1"/>
    </body>
    <body name="whiteC" pos="0.55 -0.18 0.7001">
      <freejoint name="whiteC"/>
      <geom name="whiteC_visual" class="visual" type="mesh" mesh="cup_pouring-bottle-x0.9" rgba="0.95 0.95 0.92 1"/>
      <geom name="whiteC_bottom" class="object" group="3" type="box" size="0.02566 0.02566 0.00300" pos="0 0 0.00300" density="600" rgba="0.95 0.95 0.92 1"/>
      <geom name="whiteC_rim" class="container_rim" type="box" size="0.02566 0.02566 0.00150" pos="0 0 0.08850" density="600"/>
      <geom name="whiteC_wall0" class="container_wall" type="box" size="0.00250 0.00991 0.04350" pos="0.034500 0.000000 0.04650" quat="1.00000000 0 0 0.00000000" density="600" rgba="0.95 0.95 0.92 1"/>
      <geom name="whiteC_wall1" class="container_wall" type="box" size="0.00250 0.00991 0.04350" pos="0.029878 0.017250 0.04650" quat="0.96592583 0 0 0.25881905" density="600" rgba="0.95 0.95 0.92 1"/>
      <geom name="whiteC_wall2" class="container_wall" type="box" size="0.00250 0.00991 0.04350" pos="0.017250 0.029878 0.04650" quat="0.86602540 0 0 0.50000000" density="600" rgba="0.95 0.95 0.92 1"/>
      <geom name="whiteC_wall3" class="container_wall" type="box" size="0.00250 0.00991 0.04350" pos="0.000000 0.034500 0.04650" quat="0.70710678 0 0 0.70710678" density="600" rgba="0.95 0.95 0.92 1"/>
      <geom name="whiteC_wall4" class="container_wall" type="box" size="0.00250 0.00991 0.04350" pos="-0.017250 0.029878 0.04650" quat="0.50000000 0 0 0.86602540" density="600" rgba="0.95 0.95 0.92 1"/>
      <geom name="whiteC_wall5" class="container_wall" type="box" size="0.00250 0.00991 0.04350" pos="-0.029878 0.017250 0.04650" quat="0.25881905 0 0 0.96592583" density="600" rgba="0.95 0.95 0.92 1"/>
      <geom name="whiteC_wall6" class="container_wall" type="box" size="0.00250 0.00991 0.04350" pos="-0.034500 0.000000 0.04650" quat="0.00000000 0 0 1.00000000" density="600" rgba="0.95 0.95 0.92 1"/>
      <geom name="whiteC_wall7" class="container_wall" type="box" size="0.00250 0.00991 0.04350" pos="-0.029878 -0.017250 0.04650" quat="-0.25881905 0 0 0.96592583" density="600" rgba="0.95 0.95 0.92 1"/>
      <geom name="whiteC_wall8" class="container_wall" type="box" size="0.00250 0.00991 0.04350" pos="-0.017250 -0.029878 0.04650" quat="-0.50000000 0 0 0.86602540" density="600" rgba="0.95 0.95 0.92 1"/>
      <geom name="whiteC_wall9" class="container_wall" type="box" size="0.00250 0.00991 0.04350" pos="-0.000000 -0.034500 0.04650" quat="-0.70710678 0 0 0.70710678" density="600" rgba="0.95 0.95 0.92 1"/>
      <geom name="whiteC_wall10" class="container_wall" type="box" size="0.00250 0.00991 0.04350" pos="0.017250 -0.029878 0.04650" quat="-0.86602540 0 0 0.50000000" density="600" rgba="0.95 0.95 0.92 1"/>
      <geom name="whiteC_wall11" class="container_wall" type="box" size="0.00250 0.00991 0.04350" pos="0.029878 -0.017250 0.04650" quat="-0.96592583 0 0 0.25881905" density="600" rgba="0.95 0.95 0.92 1"/>
    </body>
    <include file="../objects/water.xml"/>
  </worldbody>
  <include file="../robot/lwr4_actuators.xml"/>
  <include file="../robot/lwr4_self_contact.xml"/>
</mujoco>
