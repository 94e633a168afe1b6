#!/usr/bin/env bash
# The whole test suite: set up (install + build), check that core builds and tests without
# MuJoCo (under sanitizers) and fuzz its readers briefly, then run every ctest suite. Exits
# non-zero on any failure.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${OCTAMP_BUILD_DIR:-$root/build}"
jobs="$(nproc)"
# the sanitizer trees: -O1 as AddressSanitizer recommends (measured: the core tests run as fast
# as at -O2, the build spends a fifth less CPU), line tables from CMakeLists.txt
sanitizer_flags=(-DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -DNDEBUG" -DCMAKE_CXX_COMPILER=clang++-14)

# each stage says when it starts (seconds since the start), so a slow CI run shows where
stage() { echo "test: [$(printf '%4d' "$SECONDS") s] $*"; }

"$root/scripts/setup.sh"

stage "core stays pure (no MuJoCo or GL includes)"
if grep -rnE '#include[[:space:]]*[<"](mujoco/|GL/|osmesa)' "$root/core"; then
  echo "test: FAILED: core/ includes MuJoCo or GL headers" >&2
  exit 1
fi

stage "includes point one way (app -> experiments -> sim -> core; the teacher never includes the player's loop)"
layering_broken=no
for rule in "core:sim/|experiments/|app/" "sim:experiments/|app/" "experiments:app/" "sim/teaching:sim/execution/"; do
  if grep -rnE "#include[[:space:]]*\"(${rule#*:})" "$root/${rule%%:*}"; then layering_broken=yes; fi
done
if [ "$layering_broken" = yes ]; then
  echo "test: FAILED: an include runs back up between folders (above)" >&2
  exit 1
fi

# One clang tree (-O1 as AddressSanitizer recommends, ASan + UBSan, libFuzzer's coverage
# instrumentation) serves four checks: core builds and tests without MuJoCo, every core test
# runs under the sanitizers (a report, a leak or UB fails the test), the readers' fuzz targets
# are built and fuzzed briefly, and later, with the sim side added to the same tree (core's
# objects are reused: the flags are the same), the quick sim tests run under the sanitizers.
clang_dir="$build_dir-clang"
stage "core builds and tests alone (OCTAMP_BUILD_SIM=OFF), under ASan + UBSan"
cmake -S "$root" -B "$clang_dir" -G Ninja "${sanitizer_flags[@]}" \
  -DOCTAMP_BUILD_SIM=OFF -DOCTAMP_BUILD_BENCHMARKS=OFF -DOCTAMP_FUZZ=ON >/dev/null
cmake --build "$clang_dir" -j "$jobs"
ASAN_OPTIONS="detect_leaks=1:abort_on_error=1" UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1" \
  ctest --test-dir "$clang_dir" -j "$jobs" --output-on-failure --timeout 600

stage "fuzzing each reader for ${OCTAMP_FUZZ_SECONDS:-10} s (scripts/fuzz.sh 3600 for an hour)"
OCTAMP_FUZZ_DIR="$clang_dir" "$root/scripts/fuzz.sh" "${OCTAMP_FUZZ_SECONDS:-10}"

stage "full suite"
ctest --test-dir "$build_dir" -j "$jobs" --output-on-failure --timeout 900

# The sim tests that take seconds (label quick-sim: scene loading, physics at rest, the
# controller, grasping, water, divergence, rendering and its failure paths, the realiser, the
# teacher, the execution loop learning Table II, replaying it with the teacher off and solving
# a pouring problem) under ASan + UBSan too: MuJoCo's C API is where a wrong size or a dangling
# mjData would hide. Left out here, as the same code run over many seeds: the seeded random
# scenarios of each task and variant, the 30 stacking problems, the Fig. 8 pair, every built-in keying's
# short sequence (their keys are core's, tested under the sanitizers above; the loop's split of a
# refining key stays in) and the teacher's two longest
# lessons (10 and 13 pouring steps taught to reach a pour across the table: the teacher's code
# they run is that of its shorter tests; scripts/sanitize.sh runs the whole suite under the
# sanitizers).
stage "quick sim tests under ASan + UBSan"
cmake -S "$root" -B "$clang_dir" -G Ninja "${sanitizer_flags[@]}" \
  -DOCTAMP_BUILD_SIM=ON -DOCTAMP_BUILD_BENCHMARKS=OFF -DOCTAMP_FUZZ=ON >/dev/null
cmake --build "$clang_dir" -j "$jobs" --target octamp_quick_sim_tests
ASAN_OPTIONS="detect_leaks=1:abort_on_error=1" UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1" \
  LSAN_OPTIONS="suppressions=$root/tests/sanitizer/lsan.supp:print_suppressions=0" \
  ctest --test-dir "$clang_dir" -L quick-sim -E 'SeededScenesSettle|ThirtyStackingProblems|FigureEightPair|BuiltInKeying|PourAcrossTheMiddlePart|BroughtBackFromAPour' \
  -j "$jobs" --output-on-failure --timeout 900
stage "passed"
