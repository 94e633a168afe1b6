#!/usr/bin/env bash
# Starts a single-node Slurm cluster on localhost (munged, slurmctld, slurmd with a generated
# slurm.conf: 2 CPUs, one partition, ports of its own), submits a small batch as an array job of
# 4 shards plus the dependent merge job with scripts/slurm/submit.sh, waits for both (bounded),
# and checks that the merged folder equals the same batch run locally with `octamp run`. Every
# daemon it started is stopped by pid, also when it fails. Exit 77 (skipped) when Slurm cannot
# be started here.
#   test_slurm.sh OCTAMP SOURCE_DIR
set -uo pipefail
octamp="$1" source="$2"
skip() { echo "test_slurm: SKIPPED: $*"; exit 77; }
fail() { echo "test_slurm: FAILED: $*" >&2; exit 1; }

[ "$(id -u)" = 0 ] || skip "not root: munged, slurmctld and slurmd cannot be started as this user"
need=()
for exe in munged slurmctld slurmd sbatch; do command -v "$exe" > /dev/null || need+=("$exe"); done
if [ ${#need[@]} -gt 0 ]; then
  echo "test_slurm: installing $(grep -v '^#' "$source/scripts/slurm/debian-packages.txt" | xargs) (missing: ${need[*]})"
  # apt-get's words go into the message, not into a log left in /tmp
  apt_out="$(DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends \
    $(grep -v '^#' "$source/scripts/slurm/debian-packages.txt") 2>&1)" ||
    skip "the Slurm packages could not be installed (apt-get: $(tail -3 <<< "$apt_out" | tr '\n' ' '))"
fi

work="$(mktemp -d /tmp/octamp-slurm.XXXXXX)"
chmod 755 "$work"
pids=()
stop() {
  # every daemon this test started, by pid; then the folder
  for p in "${pids[@]}"; do kill "$p" 2> /dev/null; done
  for p in "${pids[@]}"; do
    for _ in $(seq 50); do kill -0 "$p" 2> /dev/null || break; sleep 0.1; done
    kill -9 "$p" 2> /dev/null
  done
  rm -rf "$work"
}
trap stop EXIT
started() {  # pid file, daemon name: waits for the pid file, remembers the pid
  for _ in $(seq 100); do [ -s "$1" ] && break; sleep 0.1; done
  [ -s "$1" ] || fail "$2 did not start (no $1; its log: $(tail -5 "$work"/log/* 2>/dev/null))"
  pids+=("$(cat "$1")")
}

mkdir -p "$work"/{munge,state,spool,log,results}
chmod 700 "$work/munge"
head -c 1024 /dev/urandom > "$work/munge/munge.key"
chmod 400 "$work/munge/munge.key"
munged --force --socket="$work/munge/socket" --key-file="$work/munge/munge.key" --pid-file="$work/munge/munged.pid" \
  --log-file="$work/log/munged.log" --seed-file="$work/munge/seed" || fail "munged did not start"
started "$work/munge/munged.pid" munged

port=$((20000 + $$ % 20000))
cat > "$work/slurm.conf" <<CONF
ClusterName=octamptest
SlurmctldHost=localhost
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$work/munge/socket
SlurmctldPort=$port
SlurmdPort=$((port + 1))
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/log/slurmctld.log
SlurmdLogFile=$work/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
ReturnToService=2
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MinJobAge=600
NodeName=localhost CPUs=2 RealMemory=2000 State=UNKNOWN
PartitionName=octamp Nodes=localhost Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$work/slurm.conf"
slurmctld -f "$SLURM_CONF" || fail "slurmctld did not start: $(tail -5 "$work/log/slurmctld.log")"
started "$work/slurmctld.pid" slurmctld
slurmd -f "$SLURM_CONF" -N localhost || fail "slurmd did not start: $(tail -5 "$work/log/slurmd.log")"
started "$work/slurmd.pid" slurmd
for _ in $(seq 60); do sinfo -h -o %t 2> /dev/null | grep -q idle && break; sleep 0.5; done
sinfo -h -o %t | grep -q idle || fail "the node did not come up: $(sinfo 2>&1; tail -5 "$work/log/slurmctld.log")"
echo "test_slurm: cluster up ($(sinfo -h -o '%P %D nodes %c cpus %t'))"

batch=(--task stacking --runs 4 --problems 3 --seed 11)
out="$(OCTAMP="$octamp" "$source/scripts/slurm/submit.sh" --shards 4 --cpus 1 --root "$work/results" -- "${batch[@]}")" ||
  fail "submit.sh: $out"
echo "$out"
array="$(sed -n 's/^array job \([0-9]*\) .*/\1/p' <<<"$out")" merge="$(sed -n 's/.*merge job \([0-9]*\)$/\1/p' <<<"$out")"
[ -n "$array" ] && [ -n "$merge" ] || fail "no job ids in submit.sh's output"
state() { scontrol show job "$1" 2> /dev/null | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p' | sort -u | tr '\n' ' '; }
deadline=$((SECONDS + 300))
while :; do
  s="$(state "$merge")"
  case "$s" in
    *COMPLETED*) break ;;
    *FAILED*|*CANCELLED*|*TIMEOUT*|*DEPENDENCY*) fail "merge job $merge ended $s; array: $(state "$array"); logs: $(tail -n 5 "$work"/results/slurm-*.out)" ;;
  esac
  [ $SECONDS -lt $deadline ] || fail "the jobs did not finish within 300 s (array: $(state "$array"), merge: $s)"
  sleep 1
done
echo "test_slurm: array job $array: $(state "$array"); merge job $merge: $(state "$merge")"

merged="$work/results/job_$array/batch"
for i in 0 1 2 3; do [ -f "$work/results/job_$array/shard_$i/shard.json" ] || fail "shard $i wrote no shard.json"; done
"$octamp" run "${batch[@]}" --jobs 2 --out "$work/local" > "$work/local.txt" || fail "the local batch failed: $(cat "$work/local.txt")"
cmp -s "$merged/batch.json" "$work/local/batch.json" || fail "batch.json differs: $(diff "$merged/batch.json" "$work/local/batch.json")"
cmp -s "$merged/per_problem.csv" "$work/local/per_problem.csv" || fail "per_problem.csv differs"
python3 - "$merged" "$work/local" <<'PY' || fail "the merged tables differ from the local batch's"
import csv, sys
clock = {"plan_ms", "wall_s", "query_ms", "traversal_ms", "trajectory_ms"}
def table(path):
    rows = list(csv.reader(open(path, newline="")))
    keep = [i for i, h in enumerate(rows[0]) if h not in clock]
    return [[r[i] for i in keep] for r in rows]
for name in ("problems.csv", "actions.csv", "plans.csv"):
    a, b = table(f"{sys.argv[1]}/{name}"), table(f"{sys.argv[2]}/{name}")
    if a != b:
        sys.exit(f"{name}: {len(a)} rows merged, {len(b)} local; first difference at row "
                 f"{next(i for i, (x, y) in enumerate(zip(a, b)) if x != y) if len(a) == len(b) else '-'}")
    print(f"{name}: {len(a) - 1} rows, identical but for the clock columns")
PY
[ -s "$merged/fig3_acs.png" ] || echo "test_slurm: note: no figures in the merged folder (matplotlib missing?)"
echo "test_slurm: ok (4 shards on Slurm, merged = local)"
