<!-- octamp stacking scene: KUKA LWR IV with parallel gripper, the three-part table and boxes
     whiteB, blueB, greenB (0.05 m cubes, 0.1 kg), one per table part. Scenarios move the boxes
     before a run; this file is the default initial state and loads in MuJoCo's viewer. -->
<mujoco model="octamp_stacking">
  <compiler angle="radian" autolimits="true"/>
  <!-- 5 ms Euler steps; Newton with elliptic cones and impratio so friction grasps do not creep -->
  <option timestep="0.005" integrator="Euler" solver="Newton" iterations="30" tolerance="1e-8"
          cone="elliptic" impratio="5"/>
  <size nconmax="200" njmax="800"/>
  <!-- a dimmer, matt headlight: at MuJoCo's default the top view of the table washes out -->
  <visual><global offwidth="1280" offheight="960"/><quality shadowsize="4096"/>
    <headlight ambient="0.15 0.15 0.15" diffuse="0.12 0.12 0.12" specular="0.05 0.05 0.05"/></visual>
  <include file="../common/defaults.xml"/>
  <include file="../common/assets.xml"/>
  <worldbody>
    <include file="../common/world.xml"/>
    <include file="../common/table.xml"/>
    <include file="../robot/lwr4_arm.xml"/>
    <body name="whiteB" pos="0.55 0.18 0.7251">
      <freejoint name="whiteB"/>
      <geom name="whiteB" class="object" type="box" size="0.025 0.025 0.025" mass="0.1" rgba="0.95 0.95 0.95 1"/>
    </body>
    <body name="blueB" pos="0.55 0 0.7251">
      <freejoint name="blueB"/>
      <geom name="blueB" class="object" type="box" size="0.025 0.025 0.025" mass="0.1" rgba="0.15 0.3 0.9 1"/>
    </body>
    <body name="greenB" pos="0.55 -0.18 0.7251">
      <freejoint name="greenB"/>
      <geom name="greenB" class="object" type="box" size="0.025 0.025 0.025" mass="0.1" rgba="0.15 0.75 0.25 1"/>
    </body>
  </worldbody>
  <include file="../robot/lwr4_actuators.xml"/>
  <include file="../robot/lwr4_self_contact.xml"/>
</mujoco>
