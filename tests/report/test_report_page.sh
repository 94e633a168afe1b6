#!/usr/bin/env bash
# A stacking comparison whose boxes are slid 8 cm as the hand comes (so that some actions fail),
# its report, and the page checked in headless Chromium.
#   test_report_page.sh OCTAMP ARTIFACT_DIR
set -euo pipefail
octamp="$1" artifacts="$2"
work="$(mktemp -d /tmp/octamp-report.XXXXXX)"
trap 'rm -rf "$work"' EXIT
fail() { echo "test_report_page: FAILED: $*" >&2; exit 1; }

"$octamp" compare --task stacking --problems 5 --seed 4 --jobs 2 --out "$work/cmp" \
  --set disturbance.probability=1 --set disturbance.size=0.08 > "$work/compare.txt" || fail "compare exited $?"
failures="$(awk -F, 'NR > 1 && $8 == "failed"' "$work"/cmp/{sa,ac}/actions.csv | wc -l)"
[ "$failures" -gt 0 ] || fail "the disturbed comparison had no failure to show"
"$octamp" report "$work/cmp" --jobs 2 --width 320 --height 240 > "$work/report.txt" || { cat "$work/report.txt"; fail "report exited $?"; }
cat "$work/report.txt"
page="$work/cmp/report/index.html"
# a batch without the checkpoint a failed problem started from (one made before they were kept):
# the run's earlier problems are run again to rebuild it, and the replay still runs as the batch did
first="$(awk -F, 'NR > 1 && $7 > 0 && $2 > 0 {print $2; exit}' "$work/cmp/sa/problems.csv")"
if [ -n "$first" ]; then
  rm "$work/cmp/sa/runs/run_000/checkpoints/after_problem_$(printf '%04d' $((first - 1))).sqlite"
  "$octamp" report "$work/cmp" --jobs 2 --no-videos --out "$work/rebuilt" > "$work/rebuilt.txt" || fail "report without checkpoint exited $?"
  grep -q "rebuilt by running problems 0-$((first - 1)) of the run again" "$work/rebuilt/failures/sa_run0_problem$first/replay.json" ||
    fail "the missing checkpoint was not rebuilt"
  grep -q '"reproduced": true' "$work/rebuilt/failures/sa_run0_problem$first/replay.json" || fail "the rebuilt replay differs from the batch"
fi
# `run --report` writes the page of its batch at the end
"$octamp" run --task stacking --runs 1 --problems 2 --seed 3 --jobs 1 --report --out "$work/run" > "$work/run.txt" ||
  fail "run --report exited $?"
grep -q "No action failed." "$work/run/report/index.html" || fail "run --report wrote no page for its batch"
[ -s "$page" ] || fail "no page"
grep -q "not replayed as in the batch" "$work/report.txt" && fail "a replay did not run as its batch did"

browser="$(command -v chromium || command -v chromium-browser || true)"
if [ -z "$browser" ]; then
  echo "test_report_page: skipped: Chromium is not installed (Debian package chromium; scripts/setup.sh installs it)"
  exit 77
fi
flags=(--headless --no-sandbox --disable-gpu --disable-dev-shm-usage --hide-scrollbars --user-data-dir="$work/profile")
"$browser" "${flags[@]}" --virtual-time-budget=5000 --dump-dom "file://$page" > "$work/dom.html" 2> "$work/chromium.txt" ||
  { cat "$work/chromium.txt"; fail "chromium could not load the page"; }
for id in summary table3 causes problems-sa problems-ac; do
  grep -q "<table id=\"$id\"" "$work/dom.html" || fail "the page has no table $id"
done
rows="$(grep -c '<tr class="failed">' "$work/dom.html" || true)"
[ "$rows" -gt 0 ] || fail "no problem row is marked as failed"
sections="$(grep -c '<section class="failure"' "$work/dom.html" || true)"
[ "$sections" -gt 0 ] || fail "no failure section"
# the sort script ran: clicking is what it adds, so the DOM keeps the headers and rows
grep -q "<th>seed</th>" "$work/dom.html" || fail "the problems table lost its head"

media="$(grep -oE '(src|poster)="[^"]+"' "$work/dom.html" | sed -E 's/^[a-z]+="(.*)"$/\1/' | sort -u)"
[ -n "$media" ] || fail "the page names no image or video"
videos=0
while IFS= read -r m; do
  f="$work/cmp/report/$m"
  [ -s "$f" ] || fail "the page names $m, which does not exist"
  ffprobe -v error </dev/null -show_entries stream=codec_name -of csv=p=0 "$f" | grep -q . || fail "$m does not decode"
  case "$m" in
    *.mp4) videos=$((videos + 1)); ffmpeg -nostdin -v error -i "$f" -f null - || fail "$m does not decode to its end" ;;
  esac
done <<<"$media"
[ "$videos" -gt 0 ] || fail "no video of a failed action"

mkdir -p "$artifacts"
rm -f "$artifacts/report.png"
"$browser" "${flags[@]}" --virtual-time-budget=5000 --window-size=1280,2400 --screenshot="$artifacts/report.png" "file://$page" \
  2> "$work/chromium.txt" || { cat "$work/chromium.txt"; fail "no screenshot"; }
[ "$(stat -c %s "$artifacts/report.png")" -gt 20000 ] || fail "the screenshot is nearly empty"
echo "test_report_page: ok ($failures failed actions, $sections failure sections, $videos videos; screenshot $artifacts/report.png)"
