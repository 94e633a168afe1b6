# Variant stacking-boxes-x0.8 of the stacking task, written by scripts/gen_variants.py (edit the script).
# Format: scenarios/README.md. Paths are relative to the repository root.
task: stacking
scene: models/scenes/stacking-boxes-x0.8.xml
domain: scenarios/stacking/domain.pddl
goal: scenarios/stacking/goal.pddl
table_parts: [tablel, tablem, tabler]
objects:
  - {name: whiteb, type: box, body: whiteB}
  - {name: blueb, type: box, body: blueB}
  - {name: greenb, type: box, body: greenB}
relations:
  lateral: false        # the stacking domain has no lateral relation
randomisation:
  position_jitter: 0.01 # m
  yaw_jitter_deg: 15
  settle_time: 1.0      # s
tolerances:
  max_contact_gap: 0.002
context:
  abstract_types: [box]   # box colours are ignored in action-context keys (paper Sec. IV)
  schema_targets:         # 1-based argument whose frame a motion is learned in
    pick-top: 1           # the box picked
    place-top: 2          # the support it goes onto
initial_states:           # every state the domain reaches from this problem's init where `keep` holds
  reachable_from: scenarios/stacking/problems/table2.pddl
  order: scenarios/stacking/state_order.txt   # the order seeds draw them in
  keep: ["(in hand air)"] # hand empty
teacher:                  # the skill a person uses for each operator (scenarios/README.md)
  pick-top:  {skill: grasp-from-above, object: 1}
  place-top: {skill: set-down-from-above, object: 1, target: 2}
