#!/usr/bin/env bash
# Sharding adds no work: the CPU time of a batch run whole and of the same batch run
# as N shards one after the other (each --jobs 1, so CPU time is the figure, not the wall
# clock), and the wall time of merging 100 shard folders. Prints the figures.
#   experiments/shard_bench/bench_shards.sh [OCTAMP] [RUNS] [PROBLEMS] [SHARDS]
# Targets: N shards within 5 % of the whole batch's CPU time; merging 100 shards under 1 s.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
octamp="${1:-$root/build/app/octamp}" runs="${2:-10}" problems="${3:-10}" shards="${4:-10}"
work="$(mktemp -d /tmp/octamp-shard-bench.XXXXXX)"
trap 'rm -rf "$work"' EXIT
TIMEFORMAT='%U %S %R'
cpu() { awk '{printf "%.2f", $1 + $2}' <<<"$1"; }
batch=(--task stacking --runs "$runs" --problems "$problems" --seed 3 --jobs 1)

t_whole=$( { time "$octamp" run "${batch[@]}" --out "$work/whole" > /dev/null; } 2>&1 )
t_shards=$( { time for ((i = 0; i < shards; i++)); do
  "$octamp" run "${batch[@]}" --shard "$i/$shards" --out "$work/shard_$i" > /dev/null
done; } 2>&1 )
folders=(); for ((i = 0; i < shards; i++)); do folders+=("$work/shard_$i"); done
"$octamp" merge "$work/merged" "${folders[@]}" > /dev/null
whole=$(cpu "$t_whole") sharded=$(cpu "$t_shards")
echo "stacking $runs runs x $problems problems: whole batch $whole s CPU; as $shards shards $sharded s CPU" \
     "($(awk -v a="$whole" -v b="$sharded" 'BEGIN{printf "%+.1f", (b / a - 1) * 100}') %, target within 5 %)"

# 100 shards of a 100-run batch of one problem each, then their merge
mkdir -p "$work/hundred"
for ((i = 0; i < 100; i++)); do
  "$octamp" run --task stacking --runs 100 --problems 1 --seed 3 --jobs 1 --shard "$i/100" --out "$work/hundred/s$i" > /dev/null
done
many=(); for ((i = 0; i < 100; i++)); do many+=("$work/hundred/s$i"); done
t_merge=$( { time "$octamp" merge "$work/hundred/merged" "${many[@]}" > /dev/null; } 2>&1 )
echo "merging 100 shard folders (100 runs x 1 problem, figures included): $(awk '{print $3}' <<<"$t_merge") s wall (target under 1 s)"
t_merge_tables=$( { time env OCTAMP_PYTHON=/bin/false "$octamp" merge "$work/hundred/tables" "${many[@]}" > /dev/null; } 2>&1 )
echo "  of which without the figures (matplotlib not started): $(awk '{print $3}' <<<"$t_merge_tables") s wall"
