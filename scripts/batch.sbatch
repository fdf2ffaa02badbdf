#!/bin/bash
# A Slurm job array over a batch manifest: each array task runs every N-th problem on its own node, with as many
# problems at once as it has cores. Submit from the repository root:
#   sbatch --array=0-7 scripts/batch.sbatch sweep.txt results
# then merge the shards (shard 0 holds the header):  cat results/summary-*-of-8.csv > results/summary.csv
#SBATCH --job-name=trajan-batch
#SBATCH --cpus-per-task=4
#SBATCH --time=01:00:00
set -euo pipefail
manifest=$1
out=$2
shards=${SLURM_ARRAY_TASK_COUNT:?run as a job array (sbatch --array=0-N)}
build/trajan batch "$manifest" --out "$out" --jobs "${SLURM_CPUS_PER_TASK:-1}" --shard "$SLURM_ARRAY_TASK_ID/$shards"
