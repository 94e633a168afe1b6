#!/usr/bin/env bash
# The main job: set up (install + build), then run the stacking experiment batch of paper
# Sec. IV (10 runs × 50 random problems, each run from an empty schema database) on every
# core. Ends with the one-screen summary and the paths of Figs. 3 and 4.
# Extra arguments go to `octamp run` (e.g. --seed 2, --out DIR, --runs 2, --resume after a kill).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/setup.sh"
cd "$root"
# the paper's sizes and the default folder, unless the arguments say otherwise
defaults=()
for option in "--runs 10" "--problems 50" "--out results/stacking"; do
  name="${option%% *}"
  given=no
  for a in "$@"; do
    case "$a" in "$name" | "$name="*) given=yes ;; esac
  done
  [ "$given" = no ] && defaults+=($option)
done
exec "${OCTAMP_BUILD_DIR:-$root/build}/app/octamp" run --task stacking "${defaults[@]}" "$@"
