# The pouring task (paper Sec. IV):container: ith water, two cups, three table parts.
# Format: scenarios/README.md. Paths are relative to the repository root.
task: pouring
scene: models/scenes/pouring.xml
domain: scenarios/pouring/domain.pddl
goal: scenarios/pouring/goal.pddl
table_parts: [tablel, tablem, tabler]
objects:
  - {name: bottle, type: bottle, body: bottle}: pouring
scene: models/scenes/pouring.xml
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
    pick-tck-cup: 1        # the cup lifted
    uncover: 1            # the cup lifted off the bottle
    cover: 2  (           # the bottle it goes ov!r
    pour: 1               # the cup poured into
