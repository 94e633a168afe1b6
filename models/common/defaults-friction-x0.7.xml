<!-- Written by scripts/gen_variants.py: defaults.xml with every sliding friction x0.7.
     Shared physics defaults of every octamp scene. Geom groups (what a viewer or renderer shows):
     1 generated visual meshes, 2 collision geoms that are also their own picture (table, boxes,
     gripper, water), 3 collision geoms hidden behind a mesh (arm capsules, container walls).
     Collision groups, one bit each:
     1 table/floor, 2 arm links, 4 gripper, 8 objects, 16 water, 32 container walls, 64 container
     rims. A geom's conaffinity lists the groups it meets, so arm links meet each other and the
     gripper (self-collision; the fingers do not test each other), water never touches the robot, and containers meet the table and each other
     through one flat rim or bottom plate (4 contacts) instead of a ring of 12 walls (100 and more):
     the contact list stays small, which is what keeps the scenes fast. -->
<mujoco>
  <default>
    <geom contype="0" conaffinity="0" condim="3" friction="0.56 0.005 0.0001" solref="0.01 1"
          solimp="0.95 0.99 0.001"/>
    <joint limited="true" damping="0.5" armature="0.1"/>
    <default class="visual">
      <geom contype="0" conaffinity="0" group="1" density="0"/>
    </default>
    <default class="table">
      <geom contype="1" conaffinity="30" group="2" friction="0.42 0.005 0.0001"/>
    </default>
    <default class="robot">
      <!-- collision capsules are hidden (group 3); the generated link shells are what one sees -->
      <geom contype="2" conaffinity="15" group="3" rgba="0.95 0.55 0.15 1"/>
    </default>
    <default class="gripper">
      <geom contype="4" conaffinity="11" group="2" rgba="0.3 0.3 0.32 1"/>
      <default class="pad">
        <!-- rubber pads: high sliding friction and torsional friction (condim 4) so a side grasp
             on the bottle resists its weight and the twist of a tilted pour -->
        <geom condim="4" friction="0.84 0.02 0.0001" rgba="0.1 0.1 0.1 1" solref="0.01 1"
              solimp="0.97 0.995 0.001"/>
      </default>
    </default>
    <default class="object">
      <geom contype="8" conaffinity="31" group="2" friction="0.42 0.005 0.0001"/>
    </default>
    <default class="container_wall">
      <!-- walls hold water and meet boxes, robot and gripper, never the table or other walls -->
      <geom contype="32" conaffinity="30" group="3" friction="0.42 0.005 0.0001"/>
    </default>
    <default class="container_rim">
      <!-- an invisible plate across a container's top: what a cup upside down stands on, or what
           rests on a container; water passes through it. Rims do not meet rims: a cup lowered
           upside down over the bottle passes its opening over the bottle's mouth until its floor
           rests on the mouth, the covering state (in cup bottle) the realiser builds -->
      <geom contype="64" conaffinity="15" group="3" friction="0.42 0.005 0.0001" rgba="0 0 0 0"/>
    </default>
    <default class="water">
      <!-- frictionless beads (condim 1 wins by priority) flow out of a tilted bottle like a liquid
           and cost one constraint row per contact; beads slide on three axes without turning -->
      <joint type="slide" limited="false" damping="0" armature="0"/>
      <geom type="sphere" contype="16" conaffinity="25" condim="1" priority="1" group="2"
            rgba="0.2 0.45 0.95 0.85" density="1000" solref="0.01 1"/>
    </default>
  </default>
</mujoco>
