"""scripts/context_counts.py: the contexts a batch's executions give under coarser keyings."""

import subprocess
import sys

import octamp
from conftest import SOURCE


def test_the_as_run_count_is_the_batchs_stored_contexts_and_coarser_keys_count_fewer():
    folder = octamp.run("stacking", runs=2, problems=3, seed=5, out="b", echo=False)
    p = subprocess.run([sys.executable, str(SOURCE / "scripts" / "context_counts.py"), str(folder)], capture_output=True,
                       text=True)
    assert p.returncode == 0, p.stderr
    rows = {line.split("|")[1].strip(): line.split("|")[3].strip() for line in p.stdout.splitlines()[2:]}
    stored = [max(r["acs_total"] for r in octamp.load_batch(folder).problems if r["run"] == run) for run in (0, 1)]
    assert rows["ac (as run)"] == ", ".join(map(str, stored))
    as_run = [int(n) for n in rows["ac (as run)"].split(", ")]
    merged = [int(n) for n in rows["ac, table parts merged"].split(", ")]
    alone = [int(n) for n in rows["sa (the action alone)"].split(", ")]
    assert all(s <= m <= a for s, m, a in zip(alone, merged, as_run)) and merged != as_run


def test_an_sa_batch_is_refused_with_a_reason():
    folder = octamp.run("stacking", runs=1, problems=1, seed=5, mode="sa", out="s", echo=False)
    p = subprocess.run([sys.executable, str(SOURCE / "scripts" / "context_counts.py"), str(folder)], capture_output=True,
                       text=True)
    assert p.returncode != 0 and "no action context" in p.stderr
