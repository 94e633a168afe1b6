#!/usr/bin/env bash
# The variant suite's table (docs/experiments.md, "Changed scenes"): for every scenario under
# scenarios/variants/, the 200-seed scene check and a 30-problem sequence from an empty
# database with AC and with SA (held-out batch seed 2027, run 0), then one markdown row per
# variant (scripts/variant_table.py): plans without failure, failures, demonstrations, the
# teacher's own success and the most frequent failures.
# Usage: scripts/variant_table.sh [OUT] (default results/variants), with a build in build/ (or
# $OCTAMP_BUILD_DIR). Variants run two at a time; a rerun continues where one stopped.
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
python3 "$root/scripts/variant_table.py" "$out"
