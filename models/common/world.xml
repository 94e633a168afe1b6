<!-- Floor, pedestal, lights and the named cameras front, side and top, included inside
     <worldbody>. Cameras look at the table centre (0.55, 0, 0.70). -->
<mujoco>
  <light name="key" pos="1.2 0.8 2.2" dir="-0.5 -0.3 -1" directional="true" diffuse="0.6 0.6 0.6" castshadow="true"/>
  <light name="fill" pos="-0.5 -1.0 2.0" dir="0.4 0.4 -1" directional="true" diffuse="0.3 0.3 0.3" castshadow="false"/>
  <geom name="floor" class="table" type="plane" size="3 3 0.1" material="floor"/>
  <geom name="pedestal" class="visual" type="cylinder" size="0.09 0.35" pos="0 0 0.35" rgba="0.25 0.25 0.27 1"/>
  <camera name="front" pos="1.65 0 1.25" xyaxes="0 1 0 -0.45 0 0.89" fovy="45"/>
  <camera name="side" pos="0.55 -1.25 1.15" xyaxes="1 0 0 0 0.37 0.93" fovy="45"/>
  <camera name="top" pos="1.05 0 1.75" xyaxes="0 1 0 -0.9 0 0.437" fovy="38"/>
</mujoco>
