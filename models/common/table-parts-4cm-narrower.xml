<!-- Written by scripts/gen_variants.py: table.xml with each part 4 cm narrower.
     The work table, included inside <worldbody>. Its top, at z = 0.70 m, is three adjacent parts
     tablel (+y, the robot's left), tablem and tabler (-y), each 0.18 m wide (y) and 0.30 m deep (x):
     a little over twice the widest object (the 0.08 m bottle), so an object standing in a
     neighbouring part blocks the corridor a side approach from that side needs. Each part is its
     own static body, so contacts name the part an object stands on. Colours and dark seams mark
     the parts in images. -->
<mujoco>
  <geom name="table_frame" class="visual" type="box" size="0.16 0.28 0.02" pos="0.55 0 0.64" rgba="0.35 0.25 0.18 1"/>
  <geom class="visual" type="box" size="0.02 0.02 0.31" pos="0.68 0.25 0.31" rgba="0.35 0.25 0.18 1"/>
  <geom class="visual" type="box" size="0.02 0.02 0.31" pos="0.42 0.25 0.31" rgba="0.35 0.25 0.18 1"/>
  <geom class="visual" type="box" size="0.02 0.02 0.31" pos="0.68 -0.25 0.31" rgba="0.35 0.25 0.18 1"/>
  <geom class="visual" type="box" size="0.02 0.02 0.31" pos="0.42 -0.25 0.31" rgba="0.35 0.25 0.18 1"/>
  <geom class="visual" type="box" size="0.15 0.002 0.0005" pos="0.55 0.070 0.7003" rgba="0.1 0.1 0.1 1"/>
  <geom class="visual" type="box" size="0.15 0.002 0.0005" pos="0.55 -0.070 0.7003" rgba="0.1 0.1 0.1 1"/>
  <body name="tablel" pos="0.55 0.140 0.68">
    <geom name="tablel" class="table" type="box" size="0.15 0.070 0.02" rgba="0.80 0.74 0.62 1"/>
    <site name="tablel" pos="0 0 0.02" size="0.005" rgba="0 0 0 0"/>
  </body>
  <body name="tablem" pos="0.55 0 0.68">
    <geom name="tablem" class="table" type="box" size="0.15 0.070 0.02" rgba="0.68 0.72 0.78 1"/>
    <site name="tablem" pos="0 0 0.02" size="0.005" rgba="0 0 0 0"/>
  </body>
  <body name="tabler" pos="0.55 -0.140 0.68">
    <geom name="tabler" class="table" type="box" size="0.15 0.070 0.02" rgba="0.80 0.66 0.62 1"/>
    <site name="tabler" pos="0 0 0.02" size="0.005" rgba="0 0 0 0"/>
  </body>
</mujoco>
