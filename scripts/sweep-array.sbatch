#!/bin/bash
# One shard of a clusterlab sweep per Slurm array task (doc/sweep.md, "Shards and merge"):
#   sbatch --array=0-3 scripts/sweep-array.sbatch OUT SWEEP-OPTIONS...
# The array may start anywhere and step (--array=1-4, --array=0-6:2): task
# T runs shard (T - SLURM_ARRAY_TASK_MIN) / SLURM_ARRAY_TASK_STEP of
# SLURM_ARRAY_TASK_COUNT, that is
#   clusterlab sweep SWEEP-OPTIONS --threads CPUS --shard I/N --resume --out OUT/shard-I
# --resume lets a requeued or restarted task continue where it stopped, and
# --threads SLURM_CPUS_PER_TASK keeps clusterlab to the CPUs it was given
# (without it, it would use every thread TBB sees on the node). Then merge
# the shards with the same binary:
#   sbatch --dependency=afterok:JOBID --wrap "$CLUSTERLAB merge OUT/shard-* --out OUT/all"
# CLUSTERLAB names the binary; without it, clusterlab is taken from PATH
# (after `cmake --install build/release --prefix PREFIX`, add PREFIX/bin to
# PATH or pass CLUSTERLAB=PREFIX/bin/clusterlab with sbatch --export).
# Set --time and --mem for your grid: a point of a 1M-triangle scene takes
# about a second and some 2 GB.
#SBATCH --job-name=clusterlab-sweep
#SBATCH --cpus-per-task=1
#SBATCH --time=04:00:00
#SBATCH --mem=8G
#SBATCH --requeue
#SBATCH --open-mode=append
#SBATCH --output=slurm-%A_%a.out
set -euo pipefail
out=$1
shift
clusterlab=${CLUSTERLAB:-clusterlab}
command -v "$clusterlab" > /dev/null || { echo "sweep-array: no $clusterlab (set CLUSTERLAB or PATH)" >&2; exit 2; }
task=${SLURM_ARRAY_TASK_ID:?not an array task (sbatch --array=...)}
first=${SLURM_ARRAY_TASK_MIN:-0}
step=${SLURM_ARRAY_TASK_STEP:-1}
count=${SLURM_ARRAY_TASK_COUNT:?not an array task (sbatch --array=...)}
shard=$(((task - first) / step))
# A list with gaps (--array=1,5) does not number its tasks 0..N-1 from its
# minimum: refused rather than a shard silently missed.
[ $(((task - first) % step)) -eq 0 ] && [ "$shard" -ge 0 ] && [ "$shard" -lt "$count" ] \
  || { echo "sweep-array: task $task of an array from $first by $step with $count tasks: use --array=A-B or A-B:S" >&2
       exit 2; }
exec "$clusterlab" sweep "$@" --threads "${SLURM_CPUS_PER_TASK:-1}" --shard "$shard/$count" --resume \
  --out "$out/shard-$shard"
