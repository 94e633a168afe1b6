<?xml version="1.0"?>
<!-- KUKA LWR IV kinematics: the single source of truth for the arm (tests/sim/test_kinematics.cpp
     checks models/robot/lwr4_arm.xml against it).
     Published facts: DH d1 = 0.31 m (base to shoulder A2), d3 = 0.40 m (A2 to elbow A4),
     d5 = 0.39 m (A4 to wrist A6), d7 = 0.078 m (A6 to flange); all link offsets a_i = 0 and the
     axes alternate roll/pitch (z, y, z, y, z, y, z) in the stretched-up zero posture.
     Limits A1, A3, A5, A7: +-170 deg; A2, A4, A6: +-120 deg.
     Where a roll axis (A1, A3, A5) sits along its link does not change the kinematics; it is put
     where the real arm has its housing joint (0.11 m base, 0.20 m into upper arm and forearm).
     Masses (about 16 kg arm) and inertias approximate each link as a solid cylinder of radius
     0.06 m; velocity limits follow the LWR IV data sheet (110-180 deg/s). -->
<robot name="kuka_lwr4">
  <link name="lwr_base">
    <inertial><origin xyz="0 0 0.055"/><mass value="2.0"/>
      <inertia ixx="0.0045" ixy="0" ixz="0" iyy="0.0045" iyz="0" izz="0.0049"/></inertial>
  </link>
  <link name="lwr_link1">
    <inertial><origin xyz="0 0 0.12"/><mass value="2.7"/>
      <inertia ixx="0.0114" ixy="0" ixz="0" iyy="0.0114" iyz="0" izz="0.0049"/></inertial>
  </link>
  <link name="lwr_link2">
    <inertial><origin xyz="0 0 0.08"/><mass value="2.7"/>
      <inertia ixx="0.0114" ixy="0" ixz="0" iyy="0.0114" iyz="0" izz="0.0049"/></inertial>
  </link>
  <link name="lwr_link3">
    <inertial><origin xyz="0 0 0.12"/><mass value="2.5"/>
      <inertia ixx="0.0106" ixy="0" ixz="0" iyy="0.0106" iyz="0" izz="0.0045"/></inertial>
  </link>
  <link name="lwr_link4">
    <inertial><origin xyz="0 0 0.08"/><mass value="2.5"/>
      <inertia ixx="0.0106" ixy="0" ixz="0" iyy="0.0106" iyz="0" izz="0.0045"/></inertial>
  </link>
  <link name="lwr_link5">
    <inertial><origin xyz="0 0 0.11"/><mass value="1.7"/>
      <inertia ixx="0.0066" ixy="0" ixz="0" iyy="0.0066" iyz="0" izz="0.0026"/></inertial>
  </link>
  <link name="lwr_link6">
    <inertial><origin xyz="0 0 0.0"/><mass value="1.6"/>
      <inertia ixx="0.0025" ixy="0" ixz="0" iyy="0.0025" iyz="0" izz="0.0025"/></inertial>
  </link>
  <link name="lwr_link7">
    <inertial><origin xyz="0 0 0.06"/><mass value="0.3"/>
      <inertia ixx="0.0002" ixy="0" ixz="0" iyy="0.0002" iyz="0" izz="0.0002"/></inertial>
  </link>
  <link name="lwr_flange"/>

  <joint name="lwr_a1" type="revolute">
    <parent link="lwr_base"/><child link="lwr_link1"/>
    <origin xyz="0 0 0.11" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.96705972839" upper="2.96705972839" effort="176" velocity="1.9198621772"/>
  </joint>
  <joint name="lwr_a2" type="revolute">
    <parent link="lwr_link1"/><child link="lwr_link2"/>
    <origin xyz="0 0 0.20" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2.09439510239" upper="2.09439510239" effort="176" velocity="1.9198621772"/>
  </joint>
  <joint name="lwr_a3" type="revolute">
    <parent link="lwr_link2"/><child link="lwr_link3"/>
    <origin xyz="0 0 0.20" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.96705972839" upper="2.96705972839" effort="100" velocity="2.2689280276"/>
  </joint>
  <joint name="lwr_a4" type="revolute">
    <parent link="lwr_link3"/><child link="lwr_link4"/>
    <origin xyz="0 0 0.20" rpy="0 0 0"/><axis xyz="0 -1 0"/>
    <limit lower="-2.09439510239" upper="2.09439510239" effort="100" velocity="2.2689280276"/>
  </joint>
  <joint name="lwr_a5" type="revolute">
    <parent link="lwr_link4"/><child link="lwr_link5"/>
    <origin xyz="0 0 0.20" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.96705972839" upper="2.96705972839" effort="100" velocity="2.2689280276"/>
  </joint>
  <joint name="lwr_a6" type="revolute">
    <parent link="lwr_link5"/><child link="lwr_link6"/>
    <origin xyz="0 0 0.19" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2.09439510239" upper="2.09439510239" effort="30" velocity="3.1415926536"/>
  </joint>
  <joint name="lwr_a7" type="revolute">
    <parent link="lwr_link6"/><child link="lwr_link7"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.96705972839" upper="2.96705972839" effort="30" velocity="3.1415926536"/>
  </joint>
  <joint name="lwr_flange_joint" type="fixed">
    <parent link="lwr_link7"/><child link="lwr_flange"/>
    <origin xyz="0 0 0.078" rpy="0 0 0"/>
  </joint>
</robot>
