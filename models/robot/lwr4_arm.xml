<!-- KUKA LWR IV arm with the octamp parallel gripper, included inside a scene's <worldbody>.
     Kinematics (body positions, joint axes, limits) repeat models/robot/lwr4.urdf, the single source
     of truth; tests/sim/test_kinematics.cpp checks both agree to 1e-9 m. The arm stands on a
     pedestal whose top is the robot base frame, at z = 0.70 m, level with the table top.
     Joints are torque driven (motor actuators in the scene): the octamp controller does
     impedance control with gravity compensation. Armature stands in for the reflected rotor
     inertia of the harmonic drives and keeps stiff impedance gains stable at a 4 ms step. -->
<mujoco>
  <body name="lwr_base" pos="0 0 0.70">
    <inertial pos="0 0 0.055" mass="2.0" diaginertia="0.0045 0.0045 0.0049"/>
    <geom name="lwr_base_geom" class="robot" group="2" type="cylinder" size="0.07 0.055" pos="0 0 0.055"/>
    <body name="lwr_link1" pos="0 0 0.11">
      <inertial pos="0 0 0.12" mass="2.7" diaginertia="0.0114 0.0114 0.0049"/>
      <joint name="lwr_a1" axis="0 0 1" range="-2.96705972839 2.96705972839" armature="0.4" damping="2"/>
      <geom class="visual" type="mesh" mesh="lwr_link1" rgba="0.95 0.55 0.15 1"/>
      <geom class="robot" type="capsule" size="0.06" fromto="0 0 0.03 0 0 0.2"/>
      <body name="lwr_link2" pos="0 0 0.20">
        <inertial pos="0 0 0.08" mass="2.7" diaginertia="0.0114 0.0114 0.0049"/>
        <joint name="lwr_a2" axis="0 1 0" range="-2.09439510239 2.09439510239" armature="0.4" damping="2"/>
        <geom class="visual" type="mesh" mesh="lwr_link2" rgba="0.95 0.55 0.15 1"/>
        <geom class="robot" type="capsule" size="0.06" fromto="0 0 0 0 0 0.2"/>
        <body name="lwr_link3" pos="0 0 0.20">
          <inertial pos="0 0 0.12" mass="2.5" diaginertia="0.0106 0.0106 0.0045"/>
          <joint name="lwr_a3" axis="0 0 1" range="-2.96705972839 2.96705972839" armature="0.3" damping="1.5"/>
          <geom class="visual" type="mesh" mesh="lwr_link3" rgba="0.95 0.55 0.15 1"/>
          <geom class="robot" type="capsule" size="0.055" fromto="0 0 0.03 0 0 0.2"/>
          <body name="lwr_link4" pos="0 0 0.20">
            <inertial pos="0 0 0.08" mass="2.5" diaginertia="0.0106 0.0106 0.0045"/>
            <joint name="lwr_a4" axis="0 -1 0" range="-2.09439510239 2.09439510239" armature="0.3" damping="1.5"/>
            <geom class="visual" type="mesh" mesh="lwr_link4" rgba="0.95 0.55 0.15 1"/>
            <geom class="robot" type="capsule" size="0.055" fromto="0 0 0 0 0 0.2"/>
            <body name="lwr_link5" pos="0 0 0.20">
              <inertial pos="0 0 0.11" mass="1.7" diaginertia="0.0066 0.0066 0.0026"/>
              <joint name="lwr_a5" axis="0 0 1" range="-2.96705972839 2.96705972839" armature="0.15" damping="0.8"/>
              <geom class="visual" type="mesh" mesh="lwr_link5" rgba="0.95 0.55 0.15 1"/>
              <!-- ends 2 cm below the A6 axis: the wrist sphere of link 6 covers the rest, and a
                   longer capsule would meet the flange whenever A6 bends -->
              <geom class="robot" type="capsule" size="0.05" fromto="0 0 0.03 0 0 0.12"/>
              <body name="lwr_link6" pos="0 0 0.19">
                <inertial pos="0 0 0" mass="1.6" diaginertia="0.0025 0.0025 0.0025"/>
                <joint name="lwr_a6" axis="0 1 0" range="-2.09439510239 2.09439510239" armature="0.1" damping="0.5"/>
                <geom class="visual" type="mesh" mesh="lwr_link6" rgba="0.95 0.55 0.15 1"/>
                <geom class="robot" type="sphere" size="0.055"/>
                <body name="lwr_link7" pos="0 0 0">
                  <inertial pos="0 0 0.06" mass="0.3" diaginertia="0.0002 0.0002 0.0002"/>
                  <joint name="lwr_a7" axis="0 0 1" range="-2.96705972839 2.96705972839" armature="0.05" damping="0.3"/>
                  <geom class="robot" group="2" type="cylinder" size="0.04 0.01" pos="0 0 0.068"/>
                  <site name="lwr_flange" pos="0 0 0.078" size="0.005" group="4"/>
                  <!-- parallel gripper: palm on the flange, two fingers sliding along the palm's y.
                       Pads meet at y = 0 when closed; each finger opens 0.055 m, a 0.11 m gap
                       that takes the 0.08 m bottle by its side. -->
                  <body name="gripper" pos="0 0 0.078">
                    <inertial pos="0 0 0.025" mass="0.45" diaginertia="0.0006 0.0004 0.0006"/>
                    <geom name="gripper_palm" class="gripper" type="box" size="0.03 0.075 0.02" pos="0 0 0.02"/>
                    <!-- sites in group 4: a viewer or renderer hides them unless asked (MuJoCo shows groups 0-2) -->
                    <site name="tcp" pos="0 0 0.10" size="0.006" rgba="1 0 0 0.5" group="4"/>
                    <body name="finger_l" pos="0 0 0.04">
                      <inertial pos="0 0.009 0.04" mass="0.05" diaginertia="2e-5 2e-5 1e-5"/>
                      <joint name="finger_l" type="slide" axis="0 1 0" range="0 0.055" armature="0.05" damping="10"/>
                      <geom name="finger_l_body" class="gripper" type="box" size="0.012 0.006 0.04" pos="0 0.009 0.04"/>
                      <geom name="finger_l_pad" class="pad" type="box" size="0.012 0.0015 0.0225" pos="0 0.0015 0.0575"/>
                    </body>
                    <body name="finger_r" pos="0 0 0.04">
                      <inertial pos="0 -0.009 0.04" mass="0.05" diaginertia="2e-5 2e-5 1e-5"/>
                      <joint name="finger_r" type="slide" axis="0 -1 0" range="0 0.055" armature="0.05" damping="10"/>
                      <geom name="finger_r_body" class="gripper" type="box" size="0.012 0.006 0.04" pos="0 -0.009 0.04"/>
                      <geom name="finger_r_pad" class="pad" type="box" size="0.012 0.0015 0.0225" pos="0 -0.0015 0.0575"/>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </body>
</mujoco>
