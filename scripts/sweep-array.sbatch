#!/bin/bash
# One shard of a clusterlab sweep per Slurm array task (doc/sweep.md, "Shards and merge"):
#   sbatch --array=0-3 scripts/sweep-array.sbatch OUT SWEEP-OPTIONS...
# Task I of N runs `clusterlab sweep SWEEP-OPTIONS --shard I/N --resume --out OUT/shard-I`; --resume
# lets a requeued or restarted task continue where it stopped. Then merge the shards:
#   clusterlab merge OUT/shard-* --out OUT/all
# CLUSTERLAB names the binary (default: clusterlab on PATH).
#SBATCH --job-name=clusterlab-sweep
#SBATCH --cpus-per-task=1
#SBATCH --output=slurm-%A_%a.out
set -euo pipefail
out=$1
shift
exec "${CLUSTERLAB:-clusterlab}" sweep "$@" --shard "$SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT" --resume \
  --out "$out/shard-$SLURM_ARRAY_TASK_ID"
