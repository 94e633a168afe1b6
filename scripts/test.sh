#!/usr/bin/env bash
# The whole test suite: set up (install + build), check that core builds and tests without
# MuJoCo, then run every ctest suite. Exits non-zero on any failure.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${OCTAMP_BUILD_DIR:-$root/build}"
jobs="$(nproc)"

"$root/scripts/setup.sh"

echo "test: core stays pure (no MuJoCo or GL includes)"
if grep -rnE '#include[[:space:]]*[<"](mujoco/|GL/|osmesa)' "$root/core"; then
  echo "test: FAILED: core/ includes MuJoCo or GL headers" >&2
  exit 1
fi

echo "test: core builds and tests alone (OCTAMP_BUILD_SIM=OFF)"
cmake -S "$root" -B "$build_dir-core" -DCMAKE_BUILD_TYPE=Release -DOCTAMP_BUILD_SIM=OFF -DOCTAMP_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build "$build_dir-core" -j "$jobs"
ctest --test-dir "$build_dir-core" -j "$jobs" --output-on-failure --timeout 600

echo "test: full suite"
ctest --test-dir "$build_dir" -j "$jobs" --output-on-failure --timeout 900
