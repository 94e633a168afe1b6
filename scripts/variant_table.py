#!/usr/bin/env python3
"""The variant suite's markdown table from the batch folders scripts/variant_table.sh writes:
OUT/<variant>-ac and OUT/<variant>-sa, one 30-problem sequence each. Usage: variant_table.py OUT"""
import collections
import csv
import glob
import os
import re
import sys


def category(a):
    """Who moved (the teacher or a stored motion), the operator and the first thing the physics showed."""
    cause = re.sub(r" \((peak|tilted|A[1-7] at)[^)]*\)", "", a["cause"].split(" (post-condition")[0])
    cause = re.sub(r"^(teacher|segment [^:]*): ", "", cause).split(";")[0]
    cause = re.sub(r"[0-9]+ water", "water", cause) or "post-condition not observed"
    who = "taught" if a["demonstrated"] == "1" else "stored"
    return f'{a["action"].split()[0]} ({who}): {cause}'


def main(out):
    print("| variant | AC plans without failure | AC failures | AC demonstrations | the teacher's demonstrations that went through | SA plans without failure | SA failures | SA demonstrations | most frequent failures (AC; SA) |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for d in sorted(glob.glob(os.path.join(out, "*-ac"))):
        name = os.path.basename(d)[:-3]
        row, causes = [name], []
        for mode in ("ac", "sa"):
            f = os.path.join(out, f"{name}-{mode}")
            if not os.path.exists(os.path.join(f, "summary.json")):
                row += ["–"] * (4 if mode == "ac" else 3)
                causes.append("not run")
                continue
            problems = list(csv.DictReader(open(os.path.join(f, "problems.csv"))))
            actions = list(csv.DictReader(open(os.path.join(f, "actions.csv"))))
            clean = sum(1 for p in problems if p["failures"] == "0" and p["solved"] == "1")
            failures = sum(int(p["failures"]) for p in problems)
            demos = [a for a in actions if a["demonstrated"] == "1"]
            taught_ok = sum(1 for a in demos if a["outcome"] == "ok")
            c = collections.Counter(category(a) for a in actions if a["outcome"] != "ok")
            causes.append(", ".join(f"{k} ×{n}" for k, n in c.most_common(2)) or "none")
            row += [f"{clean}/{len(problems)}", str(failures), str(len(demos))]
            if mode == "ac":
                row.append(f"{taught_ok}/{len(demos)}")
        row.append("; ".join(causes))
        print("| " + " | ".join(row) + " |")


if __name__ == "__main__":
    main(sys.argv[1])
