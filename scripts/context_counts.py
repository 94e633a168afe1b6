#!/usr/bin/env python3
"""How many action contexts a batch's executions make under other keyings.

    python3 scripts/context_counts.py BATCH_DIR

Reads the batch's actions.csv (the AC lookup key of every executed action, `pre | now | post`)
and counts, per run, the distinct keys the same executions give when a key element is left out
or merged: the table parts (tablel, tablem, tabler) as one `table`, the neighbouring actions by
their operator only, one neighbour only, and the action alone (SA). The count is of the keys the
executions ask for, not of a batch run with that keying: a coarser key reuses a motion where the
finer one asked the teacher, and whether that reuse holds is what a run would show.
"""

import csv
import statistics
import sys
from collections import defaultdict
from pathlib import Path

PARTS = {"tablel", "tablem", "tabler"}


def merge_parts(action: str) -> str:
    return " ".join("table" if w in PARTS else w for w in action.split())


def operator(action: str) -> str:
    return action.split()[0] if action not in ("", "-") else "-"


KEYINGS = {
    "ac (as run)": lambda pre, now, post: (pre, now, post),
    "ac, table parts merged": lambda pre, now, post: (merge_parts(pre), merge_parts(now), merge_parts(post)),
    "ac, neighbours by operator only": lambda pre, now, post: (operator(pre), now, operator(post)),
    "ac, neighbours by operator, parts merged": lambda pre, now, post: (operator(pre), merge_parts(now), operator(post)),
    "previous action and action": lambda pre, now, post: (pre, now),
    "action and next action": lambda pre, now, post: (now, post),
    "sa (the action alone)": lambda pre, now, post: (now,),
    "sa, table parts merged": lambda pre, now, post: (merge_parts(now),),
}


def counts(batch: Path) -> dict:
    """{keying: [distinct keys of run 0, run 1, …]}"""
    seen = defaultdict(lambda: defaultdict(set))
    with open(batch / "actions.csv", newline="") as f:
        for row in csv.DictReader(f):
            parts = [p.strip() for p in row["key"].split("|")]
            if len(parts) != 3 or parts[0] == "*":
                sys.exit(f"{batch / 'actions.csv'}: key '{row['key']}' is no action context (an SA batch keys by the action alone)")
            for name, key in KEYINGS.items():
                seen[name][int(row["run"])].add(key(*parts))
    return {name: [len(runs[r]) for r in sorted(runs)] for name, runs in seen.items()}


def main() -> None:
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    batch = Path(sys.argv[1])
    if not (batch / "actions.csv").exists():
        sys.exit(f"{batch}: no actions.csv (not a finished batch folder)")
    result = counts(batch)
    print("| keying | contexts per run (mean ± sd) | per run |\n| --- | --- | --- |")
    for name, per_run in result.items():
        sd = statistics.stdev(per_run) if len(per_run) > 1 else 0.0
        print(f"| {name} | {statistics.mean(per_run):.1f} ± {sd:.1f} | {', '.join(map(str, per_run))} |")


if __name__ == "__main__":
    main()
