#!/bin/bash
# A Slurm job array over a batch manifest (or glob): each array task runs one shard of the problems, with as many at
# once as the task has CPUs. From any folder (relative paths are the submitting folder's):
#
#   sbatch --array=0-7 --cpus-per-task=4 scripts/batch.sbatch MANIFEST OUT [--shards N] [--resume]
#   trajan batch MANIFEST --out OUT --merge          # afterwards: OUT/summary.csv in manifest order
#
# Shards: without --shards, the array's own bounds make them (task t of --array=A-B:S is shard (t - A) / S of
# (B - A) / S + 1), so --array=1-3 and --array=0-6:2 cover every problem too. To rerun one failed task give the
# count: `sbatch --array=5 scripts/batch.sbatch MANIFEST OUT --shards 8` is shard 5 of 8 (with --shards, the task id
# is the shard). --resume keeps the problems a previous submission into OUT finished (trajan batch --resume).
#
# trajan: $TRAJAN if set, else `trajan` on PATH (cmake --install), else the submitting folder's build/trajan.
# Each task logs to OUT/logs/JOB_TASK.log (Slurm's own output file is not written). Exit status, as sacct shows it:
# 0 the shard is complete (its summary written; problems that failed are error rows in it, and the merge exits 1);
# 2 bad arguments or no trajan; anything else: the task did not complete its shard (see its log), rerun it.
#SBATCH --job-name=trajan-batch
#SBATCH --time=01:00:00
#SBATCH --output=/dev/null
set -uo pipefail

task=${SLURM_ARRAY_TASK_ID:-}
job=${SLURM_ARRAY_JOB_ID:-${SLURM_JOB_ID:-local}}
fail() {  # before the log exists, the message goes beside the submission, where the user looks for it
  local code=$1
  shift
  echo "batch.sbatch: $*" >&2
  [[ -n ${log:-} ]] || echo "batch.sbatch: $*" >"${SLURM_SUBMIT_DIR:-.}/trajan-batch-${job}_${task:-none}.err"
  exit "$code"
}

[[ $# -ge 2 ]] || fail 2 "usage: sbatch --array=A-B scripts/batch.sbatch MANIFEST OUT [--shards N] [--resume]"
manifest=$1
out=$2
shift 2
shards= resume=()
while [[ $# -gt 0 ]]; do
  case $1 in
    --shards) shards=${2:-}; shift 2 || fail 2 "--shards needs a count" ;;
    --resume) resume=(--resume); shift ;;
    *) fail 2 "unknown argument '$1'" ;;
  esac
done
[[ -n $task ]] || fail 2 "run as a job array: sbatch --array=0-N ..."

mkdir -p "$out/logs" || fail 2 "cannot create $out/logs"
log=$out/logs/${job}_${task}.log
exec >"$log" 2>&1

if [[ -n $shards ]]; then
  [[ $shards =~ ^[1-9][0-9]*$ && $task -lt $shards ]] || fail 2 "--shards $shards: the task id $task must be below it"
  shard=$task
else
  step=${SLURM_ARRAY_TASK_STEP:-1}
  shards=$(((SLURM_ARRAY_TASK_MAX - SLURM_ARRAY_TASK_MIN) / step + 1))
  shard=$(((task - SLURM_ARRAY_TASK_MIN) / step))
fi

trajan=${TRAJAN:-$(command -v trajan || echo "${SLURM_SUBMIT_DIR:-.}/build/trajan")}
[[ -x $trajan ]] || fail 2 "no trajan: set TRAJAN, put an installed trajan on PATH, or submit from the repository root"

summary=$out/summary-$shard-of-$shards.csv
rm -f "$summary"  # so that its presence afterwards means this run completed the shard
echo "task $task: shard $shard of $shards, $trajan, ${SLURM_CPUS_PER_TASK:-1} at once"
"$trajan" batch "$manifest" --out "$out" --jobs "${SLURM_CPUS_PER_TASK:-1}" --shard "$shard/$shards" "${resume[@]}"
rc=$?
if [[ $rc -eq 1 && -f $summary ]]; then
  echo "task $task: shard complete; some problems failed (error rows in $summary)"
  exit 0
fi
exit $rc
