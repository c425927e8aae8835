#!/bin/bash
# The 660-run sweep (or any other: pass grid/Monte Carlo options after the script name) as a
# Slurm job array, one shard per task. Submit, then merge when every task has finished:
#
#   jobid=$(sbatch --parsable master/capture/sweep/examples/slurm_sweep.sh)
#   sbatch --dependency=afterok:$jobid --wrap "build/dualcap merge sweep-run/sweep.csv sweep-run/shard-*/sweep.csv"
#
# A task that is killed or requeued continues where it stopped (--resume), and the merge refuses
# duplicate or missing runs. Task K of an array 1-N runs shard K/N. To run some tasks again (one
# that failed or ran out of time), say how many shards there are:
#
#   SHARDS=8 sbatch --array=3,5 master/capture/sweep/examples/slurm_sweep.sh
#
# build/dualcap, sweep-run/ and the logs are relative to the folder sbatch is run in; DUALCAP=...
# and OUT=... before sbatch change the first two (sbatch passes the environment on).
# .ci/cluster runs this on a one-node Slurm cluster (4 tasks, an 8-run grid).
#SBATCH --job-name=dualcap-sweep
#SBATCH --array=1-8
#SBATCH --cpus-per-task=2
#SBATCH --time=00:30:00
#SBATCH --output=dualcap-sweep-%A_%a.log
set -euo pipefail

DUALCAP=${DUALCAP:-build/dualcap}
OUT=${OUT:-sweep-run}
K=${SLURM_ARRAY_TASK_ID:?run this as a Slurm array job (sbatch), or set SLURM_ARRAY_TASK_ID}
N=${SHARDS:-${SLURM_ARRAY_TASK_COUNT:-${SLURM_ARRAY_TASK_MAX:?}}}

mkdir -p "$OUT"
exec "$DUALCAP" sweep --shard "$K/$N" --jobs "${SLURM_CPUS_PER_TASK:-1}" --out "$OUT/shard-$K" \
  --resume --progress lines --no-figures "$@"
