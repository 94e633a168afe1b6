#!/usr/bin/env bash
# The variant suite's table (docs/experiments.md, "Changed scenes"): for every scenario under
# scenarios/variants/, the 200-seed scene check and a 30-problem sequence from an empty
# database with AC and with SA (held-out batch seed 2027, run 0), then one markdown row per
# variant: plans without failure, failures, demonstrations, the teacher's own success and the
# failures' causes. Usage: scripts/variant_table.sh [OUT] (default results/variants); a build
# in build/ (or $OCTAMP_BUILD_DIR). Variants run two at a time.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${OCTAMP_BUILD_DIR:-$root/build}"
out="${1:-$root/results/variants}"
cd "$root"
mkdir -p "$out"
if ! grep -q "PASSED" "$out/scene_check.txt" 2>/dev/null; then
  OCTAMP_SCENE_SEEDS=200 "$build/tests/sim/test_scenario_realiser" --gtest_filter='*RandomScenarios*' \
    > "$out/scene_check.txt" 2>&1 || { tail -20 "$out/scene_check.txt"; echo "scene check failed" >&2; exit 1; }
fi
jobs=()
# every variant's AC sequence first, then the SA ones
for mode in ac sa; do
  for v in scenarios/variants/*/scenario.yaml; do
    name="$(basename "$(dirname "$v")")"
    [ -f "$out/$name-$mode/summary.json" ] && continue
    rm -rf "${out:?}/$name-$mode"
    "$build/app/octamp" run --scenario "$v" --runs 1 --problems 30 --mode "$mode" --seed 2027 --jobs 1 \
      --out "$out/$name-$mode" > "$out/$name-$mode.log" 2>&1 &
    jobs+=($!)
    if [ "${#jobs[@]}" -ge 2 ]; then wait "${jobs[0]}"; jobs=("${jobs[@]:1}"); fi
  done
done
for j in "${jobs[@]}"; do wait "$j"; done
python3 - "$out" <<'PY'
import csv, collections, glob, os, re, sys
out = sys.argv[1]
print("| variant | AC plans without failure | AC failures | AC demonstrations | teacher's demonstrations that succeeded | SA plans without failure | SA failures | SA demonstrations | causes (AC; SA) |")
print("| --- | --- | --- | --- | --- | --- | --- | --- | --- |")
for d in sorted(glob.glob(os.path.join(out, "*-ac"))):
    name = os.path.basename(d)[:-3]
    row = [name]
    causes = []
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
        def category(cause):  # the cause without its forces, links and the facts read back
            cause = re.sub(r" \((peak|tilted|post-condition)[^)]*\)?", "", cause.split(" (post-condition")[0])
            return cause[:60]
        c = collections.Counter(category(a["cause"]) for a in actions if a["outcome"] != "ok")
        causes.append(", ".join(f"{k} ×{n}" for k, n in c.most_common(3)) or "none")
        row += [f"{clean}/{len(problems)}", str(failures), str(len(demos))]
        if mode == "ac":
            row.append(f"{taught_ok}/{len(demos)}")
    row.append("; ".join(causes))
    print("| " + " | ".join(row) + " |")
PY
