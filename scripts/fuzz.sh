#!/usr/bin/env bash
# Builds the libFuzzer targets (tests/fuzz: clang-14, ASan + UBSan, core only) and runs each for
# SECONDS (default 30; an hour: scripts/fuzz.sh 3600). Seed corpora are the repository's own
# files; each format has a dictionary of its keywords (tests/fuzz/dict/). A crash, a hang over
# 1 s, a leak or a sanitizer report fails the run; the input is kept in
# $OCTAMP_FUZZ_DIR/findings/ (turn it into a regression test: tests/core/test_fuzz_regressions.cpp).
# The corpora grow across runs in $OCTAMP_FUZZ_DIR/corpus/ (default build-fuzz/); the mutation
# seed is OCTAMP_FUZZ_SEED (default 1), so a run from the same corpus repeats itself.
#   scripts/fuzz.sh [SECONDS] [TARGET…]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seconds="${1:-30}"
shift || true
build="${OCTAMP_FUZZ_DIR:-$root/build-fuzz}"
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(pddl plan knowledge_base primitive_text scenario schema_database)

cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++-14 \
  -DOCTAMP_BUILD_SIM=OFF -DOCTAMP_BUILD_BENCHMARKS=OFF -DOCTAMP_FUZZ=ON > /dev/null
cmake --build "$build" --target $(printf 'fuzz_%s ' "${targets[@]}")

# seed corpora: the repository's own files of each format (tests/fuzz/seeds holds those that
# exist only inside a database: knowledge-base and primitive texts, a small schema database)
seeds="$build/seeds"
rm -rf "$seeds"
mkdir -p "$seeds"/{pddl,plan,scenario}
cp -r "$root"/tests/fuzz/seeds/* "$seeds/"
n=0
pair() { { cat "$1"; printf '\0'; cat "$2"; } > "$seeds/pddl/pair_$((n++)).pddl"; }
for task in "$root"/scenarios/*/; do
  [ -f "$task/domain.pddl" ] || continue  # scenarios/variants/ holds scenario files only
  cp "$task/domain.pddl" "$seeds/pddl/domain_$((n++)).pddl"
  for prob in "$task"/problems/*.pddl; do pair "$task/domain.pddl" "$prob"; done
  cp "$task/scenario.yaml" "$seeds/scenario/$(basename "$task").yaml"
done
for variant in "$root"/scenarios/variants/*/scenario.yaml; do
  cp "$variant" "$seeds/scenario/$(basename "$(dirname "$variant")").yaml"
done
data="$root/tests/core/data"
for prob in "$data"/blocksworld-[0-9]*.pddl "$data"/blocksworld-unsolvable.pddl; do pair "$data/blocksworld-domain.pddl" "$prob"; done
pair "$data/gripper-domain.pddl" "$data/gripper-4balls.pddl"
printf '(pick-top whiteb blueb)\n(place-top whiteb tablel)\n; cost = 2 (unit cost)\n' > "$seeds/plan/table2_start.plan"

mkdir -p "$build/findings"
failed=()
for t in "${targets[@]}"; do
  corpus="$build/corpus/$t"
  mkdir -p "$corpus"
  dict=()
  [ -f "$root/tests/fuzz/dict/$t.dict" ] && dict=(-dict="$root/tests/fuzz/dict/$t.dict")
  log="$build/fuzz_$t.log"
  echo "fuzz: $t for $seconds s"
  if "$build/tests/fuzz/fuzz_$t" "$corpus" "$seeds/$t" "${dict[@]}" -max_total_time="$seconds" -timeout=1 \
       -rss_limit_mb=2048 -seed="${OCTAMP_FUZZ_SEED:-1}" -artifact_prefix="$build/findings/${t}_" \
       -print_final_stats=1 > "$log" 2>&1; then
    execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
    edges=$(grep -o 'cov: [0-9]*' "$log" | tail -1 | cut -d' ' -f2)
    echo "fuzz: $t ok: ${execs:-?} inputs, ${edges:-?} edges covered, corpus $(ls "$corpus" | wc -l) files"
  else
    failed+=("$t")
    echo "fuzz: $t FAILED (log $log, input in $build/findings/):" >&2
    grep -E "ERROR|SUMMARY|Test unit written" "$log" | head -5 >&2
  fi
done
[ ${#failed[@]} -eq 0 ] || { echo "fuzz: FAILED: ${failed[*]}" >&2; exit 1; }
