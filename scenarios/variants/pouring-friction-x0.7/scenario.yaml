# Variant pouring-friction-x0.7 of the pouring task, written by scripts/gen_variants.py (edit the script).
# Format: scenarios/README.md. Paths are relative to the repository root.
task: pouring
scene: models/scenes/pouring-friction-x0.7.xml
domain: scenarios/pouring/domain.pddl
goal: scenarios/pouring/goal.pddl
table_parts: [tablel, tablem, tabler]
objects:
  - {name: bottle, type: bottle, body: bottle}
  - {name: whitec, type: cup, body: whiteC, holds_objects: true}
  - {name: redc,   type: cup, body: redC,   holds_objects: true}
water:
  container: bottle     # the beads start inside this body's cavity
relations:
  lateral: true
randomisation:
  position_jitter: 0.01 # m
  yaw_jitter_deg: 15
  settle_time: 1.5      # s: the beads need longer to come to rest
tolerances:
  max_contact_gap: 0.002
  min_water_particles: 5
  containment_margin: 0.002
context:
  abstract_types: []      # every object keeps its name: the cups differ in what they are for
  schema_targets:         # 1-based argument whose frame a motion is learned in
    pick-top: 1
    place-top: 2
    pick-bottom: 1
    place-bottom: 2
    pick-side: 1
    pick-side-inverted: 1
    place-side: 2
    place-side-inverted: 2
    stack-cup: 2          # the cup it goes onto
    unstack-cup: 1        # the cup lifted
    uncover: 1            # the cup lifted off the bottle
    cover: 2              # the bottle it goes over
    pour: 1               # the cup poured into
initial_states:           # every state the domain reaches from this problem's init where `keep` holds
  reachable_from: scenarios/pouring/problems/table2.pddl
  order: scenarios/pouring/state_order.txt   # the order seeds draw them in
  keep: ["(in hand air)", "(in bottle water)"]   # hand empty, nothing poured yet: 60 states
teacher:                  # the skill a person uses for each operator (scenarios/README.md)
  pick-top:            {skill: grasp-from-above, object: 1, grip: rim}
  place-top:           {skill: set-down-from-above, object: 1, target: 2}
  pick-bottom:         {skill: grasp-from-above, object: 1, grip: bottom}
  unstack-cup:         {skill: grasp-from-above, object: 1, grip: bottom, lift_clear: true}
  uncover:             {skill: grasp-from-above, object: 1, grip: over-neck, lift_clear: true}
  place-bottom:        {skill: set-down-from-above, object: 1, target: 2}
  stack-cup:           {skill: set-down-from-above, object: 1, target: 2}
  cover:               {skill: set-down-from-above, object: 1, target: 2, rest: over-neck}
  pick-side:           {skill: grasp-by-side, object: 1}
  pick-side-inverted:  {skill: grasp-by-side, object: 1}
  place-side:          {skill: set-down-by-side, object: 1, target: 2, upright: true}
  place-side-inverted: {skill: set-down-by-side, object: 1, target: 2, upright: false}
  pour:                {skill: pour, object: 2, target: 1}
