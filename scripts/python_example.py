#!/usr/bin/env python3
"""octamp from Python: plan a PDDL problem, look at a scene, solve a problem, compare SA with AC
on a short sequence, try a keying of one's own, and plot from the batch tables.

    PYTHONPATH=build/python python3 scripts/python_example.py [OUT]

Writes scene.png, compare/ (the comparison folder) and demonstrations.png into OUT (default
example-out). docs/python.md explains each call.
"""

import sys
from pathlib import Path

import octamp

out = Path(sys.argv[1] if len(sys.argv) > 1 else "example-out")
out.mkdir(parents=True, exist_ok=True)
data = Path(octamp.data_dir()[0])

# 1. the planner alone
p = octamp.plan(data / "scenarios/stacking/domain.pddl", data / "scenarios/stacking/problems/table2.pddl")
print(f"Table II stacking: {p.length} steps, {p.expanded} expansions, {p.time_s['total'] * 1e3:.2f} ms ({p.heuristic})")

# 2. a settled scene: its facts, and a frame of it
scene = octamp.Scene("pouring", seed=3)
print(f"pouring seed 3 settles in {scene.settled_time:.2f} s: {len(scene.facts)} facts, e.g. {scene.facts[0]}")
try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    plt = None
if plt is not None:
    plt.imsave(out / "scene.png", scene.render(480, 360))

# 3. one problem end to end: realised, planned, executed through action contexts
report = octamp.solve("stacking", seed=1)
print(f"stacking seed 1: {'solved' if report.solved else 'not solved'}, {len(report.actions)} actions, "
      f"{report.demonstrations} demonstrated, {report.sim_seconds:.1f} s simulated")

# 4. SA against AC on the same short sequence (paper Table III)
folder = octamp.compare("stacking", problems=4, seed=2, out=out / "compare", resume=(out / "compare").exists(), echo=False)
comparison = octamp.load_batch(folder)
for row in comparison.table3:
    if row["source"] == "octamp":
        print(f"{row['mode']}: {row['demonstrations']} demonstrations, {row['failures']} failures, "
              f"{row['without_failure']}/{row['problems']} plans without failure")


# 5. a keying of one's own: the action and the step before it (no look ahead)
def before_only(step):
    return (step.abstract(step.previous), step.abstract(step.action), "")


mine = octamp.solve("stacking", seed=1, keying=before_only)
print(f"before_only keying: {mine.demonstrations} demonstrations; keys like '{mine.actions[1].key}'")

# 6. a figure from the tables: demonstrations per problem, both modes
if plt is not None:
    fig, ax = plt.subplots(figsize=(5, 3))
    for mode, batch in comparison.batches.items():
        ax.plot([r["problem"] for r in batch.problems], [r["demonstrations"] for r in batch.problems], marker="o", label=mode)
    ax.set_xlabel("problem")
    ax.set_ylabel("demonstrations")
    ax.legend()
    fig.tight_layout()
    fig.savefig(out / "demonstrations.png", dpi=100)
print(f"wrote {out}")
