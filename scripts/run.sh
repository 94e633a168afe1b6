#!/usr/bin/env bash
# The main job: set up (install + build) and run octamp's current headline experiment.
# Extra arguments are passed to `octamp examples` (e.g. --search gbfs).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/setup.sh"
exec "${OCTAMP_BUILD_DIR:-$root/build}/app/octamp" examples "$@"
