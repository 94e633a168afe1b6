#!/usr/bin/env bash
# The main job: set up (install + build), then run the stacking experiment batch of paper
# Sec. IV (10 runs × 50 random problems, each run from an empty schema database) on every
# core. Ends with the one-screen summary and the paths of Figs. 3 and 4.
# Extra arguments go to `octamp run` (e.g. --seed 2, --out DIR, --resume after a kill).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/setup.sh"
cd "$root"
exec "${OCTAMP_BUILD_DIR:-$root/build}/app/octamp" run --task stacking --runs 10 --problems 50 --out results/stacking "$@"
