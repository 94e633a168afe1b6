#!/usr/bin/env bash
#SBATCH --job-name=octamp-shard
#SBATCH --cpus-per-task=2
# One shard of an octamp batch as one task of a Slurm array job (one task per shard):
#   sbatch --array=0-<N-1> scripts/slurm/octamp-shard.sbatch ROOT N OCTAMP-RUN-OPTIONS…
# Task I runs `octamp run --shard I/N --jobs <cpus of the task> --resume` into
# ROOT/job_<array job id>/shard_I. scripts/slurm/submit.sh submits it together with the merge.
# Failed tasks are redone into the same folder by naming it:
#   OCTAMP_JOB_DIR=ROOT/job_<J> sbatch --array=3,7 scripts/slurm/octamp-shard.sbatch ROOT N OPTIONS…
# (--resume makes a task that ran before continue where it stopped).
set -euo pipefail
root="$1" shards="$2"
shift 2
dir="${OCTAMP_JOB_DIR:-$root/job_${SLURM_ARRAY_JOB_ID}}"
mkdir -p "$dir"
exec "${OCTAMP:-octamp}" run --shard "${SLURM_ARRAY_TASK_ID}/${shards}" --jobs "${SLURM_CPUS_PER_TASK:-1}" \
  --out "$dir/shard_${SLURM_ARRAY_TASK_ID}" --resume "$@"
