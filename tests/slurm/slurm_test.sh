#!/usr/bin/env bash
# scripts/batch.sbatch on a real one-node Slurm (issue 17): munged, slurmctld and slurmd from Debian, started here in
# a scratch folder with their own ports and socket (no systemd, nothing of the machine's configuration used), and
# stopped by PID at the end. Job arrays are submitted from a folder that is not the repository, over a manifest of
# every shipped problem (generate) and some optimise entries; each merged summary must equal the local batch's row
# for row. Run as root (the daemons run as root here). Usage: slurm_test.sh TRAJAN SOURCE_DIR
set -uo pipefail
trajan=$(realpath "$1")
source_dir=$(realpath "$2")
work=$(mktemp -d /tmp/trajan-slurm.XXXXXX)
passed=0 failed=0
check() {
  local name=$1
  shift
  if "$@"; then passed=$((passed + 1)); else echo "FAIL: $name"; failed=$((failed + 1)); fi
}

pids=()
stop() {
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null; done
  for pid in "${pids[@]}"; do
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
  done
  rm -rf "$work"
}
trap stop EXIT

# munge: its own key and socket.
mkdir -p "$work/munge" "$work/state" "$work/spool" && chmod 700 "$work/munge"
mungekey --create --keyfile "$work/munge/munge.key" || exit 1
munged -f --key-file="$work/munge/munge.key" --socket="$work/munge/socket" --pid-file="$work/munge/munged.pid" \
  --log-file="$work/munge/munged.log" --seed-file="$work/munge/munged.seed" || exit 1
pids+=("$(cat "$work/munge/munged.pid")")

# Ports above the usual 6817/6818, picked per run so that a second run (or a real Slurm) does not clash.
port=$((20000 + RANDOM % 20000))
host=$(hostname -s)
# 12 CPUs declared on a smaller machine (config_overrides), so that a 12-task array runs at once: the tasks are light.
# Addresses are given, so the host name need not resolve.
cat >"$work/slurm.conf" <<EOF
ClusterName=trajan-ci
SlurmctldHost=$host(127.0.0.1)
SlurmUser=root
SlurmdUser=root
SlurmctldPort=$port
SlurmdPort=$((port + 1))
AuthType=auth/munge
AuthInfo=socket=$work/munge/socket
CredType=cred/munge
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
SlurmdParameters=config_overrides
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
MpiDefault=none
NodeName=$host NodeAddr=127.0.0.1 CPUs=12 State=UNKNOWN
PartitionName=ci Nodes=ALL Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF=$work/slurm.conf
slurmctld -i || { cat "$work/slurmctld.log"; exit 1; }
for _ in $(seq 50); do [[ -s $work/slurmctld.pid ]] && break; sleep 0.1; done
pids+=("$(cat "$work/slurmctld.pid")")
slurmd || { cat "$work/slurmd.log"; exit 1; }
for _ in $(seq 50); do [[ -s $work/slurmd.pid ]] && break; sleep 0.1; done
pids+=("$(cat "$work/slurmd.pid")")
for _ in $(seq 100); do sinfo -h -o %t 2>/dev/null | grep -q idle && break; sleep 0.2; done
check "the one-node cluster is up" bash -c 'sinfo -h -o %t | grep -q idle'

# The manifest, in a folder that is not the repository: every shipped problem, and three optimise entries.
submit=$work/elsewhere
mkdir -p "$submit"
cd "$submit" || exit 1
{
  printf '%s\n' "$source_dir"/problems/*.yaml
  echo "$source_dir/problems/biagiotti_ex_3_12.yaml optimise"
  echo "$source_dir/problems/cubic_three_via_points.yaml generate --profile quintic"
  echo "$source_dir/problems/default.yaml generate --profile double-s-stop"
} >manifest.txt
"$trajan" batch manifest.txt --out local --jobs 2 >/dev/null 2>&1
check "the local batch runs every problem" awk -F, 'NR > 1 { n++; if ($4 != "ok") bad = 1 } END { exit bad || n != 15 }' local/summary.csv

# Submits an array and waits for it (polling: sbatch --wait sleeps up to 30 s between looks).
submit_array() {
  local job
  job=$(TRAJAN=$trajan sbatch --parsable "$@") || return 1
  for _ in $(seq 600); do
    [[ -z $(squeue -h -j "$job" 2>/dev/null) ]] && return 0
    sleep 0.2
  done
  echo "job $job did not finish in 120 s"
  return 1
}
merged_equals_local() {  # OUT
  "$trajan" batch manifest.txt --out "$1" --merge >/dev/null && cmp -s "$1/summary.csv" local/summary.csv
}
sbatch_script=$source_dir/scripts/batch.sbatch

submit_array --array=0-2 "$sbatch_script" manifest.txt out3
check "3 tasks: the merged summary equals the local batch's" merged_equals_local out3
check "3 tasks: logs in OUT/logs, none beside the submission" bash -c \
  '[[ $(ls out3/logs | wc -l) -eq 3 ]] && ! ls slurm-*.out trajan-batch-*.err >/dev/null 2>&1'

submit_array --array=0-11 "$sbatch_script" manifest.txt out12
check "12 tasks: the merged summary equals the local batch's" merged_equals_local out12

# A failed task rerun alone: the shard count given, the task id is the shard.
rm out12/summary-5-of-12.csv
check "12 tasks with one missing: the merge refuses" bash -c \
  '! "$0" batch manifest.txt --out out12 --merge >refused.txt 2>&1 && grep -q "summary-5-of-12.csv is missing" refused.txt' \
  "$trajan"
submit_array --array=5 "$sbatch_script" manifest.txt out12 --shards 12
check "task 5 of 12 rerun alone: the merged summary equals the local batch's" merged_equals_local out12

# Arrays that do not start at 0 or step: the shards come from the array's bounds.
submit_array --array=1-3 "$sbatch_script" manifest.txt out_from1
check "--array=1-3: every problem, in order" merged_equals_local out_from1
submit_array --array=0-6:2 "$sbatch_script" manifest.txt out_step2
check "--array=0-6:2: every problem, in order" merged_equals_local out_step2

# A resubmitted array with --resume runs nothing again.
submit_array --array=0-2 "$sbatch_script" manifest.txt out3 --resume
check "--resume: every task kept its finished problems" bash -c \
  '[[ $(grep -l "finished problems kept, 0 to run" out3/logs/*.log | wc -l) -eq 3 ]]'
check "--resume: the merged summary is unchanged" merged_equals_local out3

# A shard holding a failing problem completes (exit 0, its error row in the shard); the merge exits 1.
printf 'name: bad\nlimits: {velocity: [1], acceleration: [1], jerk: [1]}\nwaypoints:\n  - q: [0]\n  - q: [nan]\n' \
  >bad.yaml
printf '%s\n' "$source_dir/problems/default.yaml" "$submit/bad.yaml" >failing.txt
job=$(TRAJAN=$trajan sbatch --parsable --array=0-1 "$sbatch_script" failing.txt out_fail)
for _ in $(seq 600); do [[ -z $(squeue -h -j "$job") ]] && break; sleep 0.2; done
check "a failing problem: both tasks completed their shards" bash -c \
  '[[ -f out_fail/summary-0-of-2.csv && -f out_fail/summary-1-of-2.csv ]] && grep -q "some problems failed" out_fail/logs/*_1.log'
"$trajan" batch failing.txt --out out_fail --merge >/dev/null 2>&1
check "a failing problem: the merge exits 1 with the error row" bash -c \
  '[[ $0 -eq 1 ]] && grep -q "^1,.*bad.yaml,generate,error,2," out_fail/summary.csv' $?

# Bad arguments: exit 2, the message beside the submission (no log folder yet).
job=$(sbatch --parsable --array=0 "$sbatch_script")
for _ in $(seq 600); do [[ -z $(squeue -h -j "$job") ]] && break; sleep 0.2; done
check "no arguments: the usage beside the submission" grep -q "usage: sbatch" "trajan-batch-${job}_0.err"

echo "slurm: $passed passed, $failed failed"
[[ $failed -eq 0 ]]
