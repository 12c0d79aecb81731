#!/usr/bin/env bash
# ctest, without Slurm: scripts/sweep-array.sbatch numbers its shards from
# any array range. It is run as Slurm would run each task, with the array's
# variables set and CLUSTERLAB a stub that prints its arguments: --array=1-4,
# 0-3 and 0-6:2 each give shards 0/4 to 3/4, --threads follows
# SLURM_CPUS_PER_TASK, and a task outside a contiguous range is refused.
#   slurm_array.sh SOURCE_DIR WORK_FOLDER
set -uo pipefail
script=$1/scripts/sweep-array.sbatch work=$2
rm -rf "$work" && mkdir -p "$work" || exit 1
fail() { echo "slurm_array: $*" >&2; exit 1; }
printf '#!/bin/sh\necho "$@"\n' > "$work/stub" && chmod +x "$work/stub"
# task ID MIN STEP COUNT: the stub's arguments for that task.
task() {
  env CLUSTERLAB="$work/stub" SLURM_ARRAY_TASK_ID=$1 SLURM_ARRAY_TASK_MIN=$2 SLURM_ARRAY_TASK_STEP=$3 \
    SLURM_ARRAY_TASK_COUNT=$4 SLURM_CPUS_PER_TASK=3 bash "$script" OUT --scene terrain
}
for range in "1 4 1" "0 3 1" "0 6 2"; do
  read -r first last step <<< "$range"
  shards=""
  for ((id = first; id <= last; id += step)); do
    args=$(task "$id" "$first" "$step" 4) || fail "task $id of $first-$last:$step failed"
    [[ $args == *"--threads 3 "* ]] || fail "no --threads from SLURM_CPUS_PER_TASK: $args"
    shards+=" $(grep -o -- '--shard [0-9]*/[0-9]*' <<< "$args" | cut -d' ' -f2)"
    [[ $args == *"--out OUT/shard-$(((id - first) / step))"* ]] || fail "task $id writes elsewhere: $args"
  done
  [ "$shards" = " 0/4 1/4 2/4 3/4" ] || fail "--array=$first-$last:$step ran shards$shards"
  echo "slurm_array: --array=$first-$last:$step runs shards$shards"
done
task 5 1 1 2 > /dev/null 2>&1 && fail "task 5 of a 2-task list from 1 (--array=1,5) was accepted"
env -u SLURM_ARRAY_TASK_ID CLUSTERLAB="$work/stub" bash "$script" OUT > /dev/null 2>&1 && fail "ran outside an array"
echo "slurm_array: a list with gaps and a job outside an array are refused"
