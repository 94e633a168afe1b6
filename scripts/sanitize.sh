#!/usr/bin/env bash
# The whole test suite under AddressSanitizer + UBSan: a build of its own (g++ 12,
# RelWithDebInfo, -DOCTAMP_SANITIZE=ON) in build-sanitize/, then ctest. A sanitizer report, a
# leak (LeakSanitizer; tests/sanitizer/lsan.supp names the libraries outside octamp whose
# allocations it does not count) or UB fails the test it occurs in.
#   scripts/sanitize.sh [CTEST-ARGUMENTS…]      e.g. scripts/sanitize.sh -L core  or  -R Search
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${OCTAMP_SANITIZE_DIR:-$root/build-sanitize}"
jobs="$(nproc)"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DOCTAMP_SANITIZE=ON \
  -DOCTAMP_BUILD_BENCHMARKS=OFF > /dev/null
cmake --build "$build" -j "$jobs"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export LSAN_OPTIONS="suppressions=$root/tests/sanitizer/lsan.supp:print_suppressions=0"
ctest --test-dir "$build" -j "$jobs" --output-on-failure --timeout 3600 "$@"
