#!/usr/bin/env bash
# Submits an octamp batch to Slurm: an array job of N shards and a merge job that runs when all
# of them succeeded. Prints the job ids and where the merged batch will be.
#   scripts/slurm/submit.sh --shards N [--root DIR] [--cpus C] [--sbatch "EXTRA OPTIONS"] -- OCTAMP-RUN-OPTIONS…
# e.g. a 100 × 50 stacking sweep point on 25 tasks of 4 cores:
#   scripts/slurm/submit.sh --shards 25 --cpus 4 --root results/slurm -- \
#     --task stacking --runs 100 --problems 50 --seed 1 --set segmentation.radius=0.25
# OCTAMP names the octamp program (default: build/app/octamp of this checkout, else octamp on PATH).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
shards="" root="results/slurm" cpus=2 extra=""
while [ $# -gt 0 ]; do
  case "$1" in
    --shards) shards="$2"; shift 2 ;;
    --root) root="$2"; shift 2 ;;
    --cpus) cpus="$2"; shift 2 ;;
    --sbatch) extra="$2"; shift 2 ;;
    --) shift; break ;;
    *) echo "submit.sh: unknown option '$1' (options of octamp run go after --)" >&2; exit 2 ;;
  esac
done
if ! [[ "$shards" =~ ^[1-9][0-9]*$ ]]; then
  echo "submit.sh: --shards N (a positive number) is required" >&2
  exit 2
fi
for a in "$@"; do
  case "$a" in
    --out|--out=*|--shard|--shard=*|--jobs|--jobs=*|--resume)
      echo "submit.sh: '$a' is set per shard by the array job; leave it out" >&2; exit 2 ;;
  esac
done
if [ -z "${OCTAMP:-}" ]; then
  if [ -x "$here/../../build/app/octamp" ]; then OCTAMP="$(cd "$here/../../build/app" && pwd)/octamp"; else OCTAMP=octamp; fi
fi
mkdir -p "$root"
root="$(cd "$root" && pwd)"
# shellcheck disable=SC2086 # $extra holds several sbatch options
array=$(sbatch --parsable --array="0-$((shards - 1))" --cpus-per-task="$cpus" --output="$root/slurm-%A_%a.out" \
  --export=ALL,OCTAMP="$OCTAMP" $extra "$here/octamp-shard.sbatch" "$root" "$shards" "$@")
array="${array%%;*}"
# shellcheck disable=SC2086
merge=$(sbatch --parsable --dependency="afterok:$array" --output="$root/slurm-%j.out" \
  --export=ALL,OCTAMP="$OCTAMP" $extra "$here/octamp-merge.sbatch" "$root/job_$array" "$shards")
merge="${merge%%;*}"
echo "array job $array ($shards shards, $cpus cpus each), merge job $merge"
echo "shards: $root/job_$array/shard_*   batch: $root/job_$array/batch   logs: $root/slurm-${array}_*.out"
