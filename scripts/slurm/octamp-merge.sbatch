#!/usr/bin/env bash
#SBATCH --job-name=octamp-merge
#SBATCH --cpus-per-task=1
# Joins the N shard folders of an array job into the batch folder DIR/batch (tables, summary,
# figures, as one machine makes them). Submitted by scripts/slurm/submit.sh with
# --dependency=afterok:<array job>, so it runs only when every shard succeeded:
#   sbatch --dependency=afterok:J scripts/slurm/octamp-merge.sbatch ROOT/job_J N
set -euo pipefail
dir="$1" shards="$2"
folders=()
for ((i = 0; i < shards; i++)); do folders+=("$dir/shard_$i"); done
exec "${OCTAMP:-octamp}" merge "$dir/batch" "${folders[@]}"
