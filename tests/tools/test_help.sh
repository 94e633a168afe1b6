#!/usr/bin/env bash
# Each experiment tool given --help prints its usage, exits 0 and writes nothing (they used to
# take "--help" as their output folder or count); given a negative count it exits non-zero.
#   test_help.sh TOOL…
set -uo pipefail
work="$(mktemp -d /tmp/octamp-tools.XXXXXX)"
trap 'rm -rf "$work"' EXIT
cd "$work"
status=0
for tool in "$@"; do
  name="$(basename "$tool")"
  out="$(timeout 20 "$tool" --help 2>&1)"
  rc=$?
  if [ $rc -ne 0 ] || ! grep -q "Usage" <<<"$out"; then
    echo "FAILED: $name --help exited $rc: $(head -3 <<<"$out")"; status=1
  fi
  if [ -n "$(ls -A "$work")" ]; then
    echo "FAILED: $name --help wrote $(ls -A "$work")"; status=1
    rm -rf "${work:?}"/* "${work:?}"/.[!.]* 2>/dev/null
  fi
  case "$name" in
    pick_place_rates|bench_sim)
      if timeout 20 "$tool" -5 > /dev/null 2>&1; then echo "FAILED: $name -5 was accepted"; status=1; fi ;;
  esac
done
[ $status -eq 0 ] && echo "ok: $# tools"
exit $status
