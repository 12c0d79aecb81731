#!/usr/bin/env bash
# ctest: a sweep killed (SIGKILL, with a cut-off last line) or interrupted
# (SIGINT: exit 130, the points kept) after some points and resumed gives
# the same records as an uninterrupted one.
#   sweep_resume.sh CLUSTERLAB WORKDIR
set -uo pipefail
clusterlab=$1 work=$2
fail() { echo "sweep_resume: $*" >&2; exit 1; }
command -v jq > /dev/null || fail "jq is not installed (scripts/install-deps.sh)"
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1

grid=(--scene terrain --triangles 60000 --width 64 --height 48 --ao-samples 2 --threads 1 --no-images
      --method clusterlib --underfill 0,0.25,0.5,1 --overlap 0,1)
strip='del(.clustering_seconds, .primary_mrays_flat, .ao_mrays_flat, .primary_mrays_two_level,
           .ao_mrays_two_level, .primary_ratio, .ao_ratio, .build, .spread, .estimators, .load)'
"$clusterlab" sweep "${grid[@]}" --out whole > /dev/null || fail "the uninterrupted sweep failed"
jq -cS "$strip" whole/points.jsonl > whole.records
[ "$(wc -l < whole.records)" -eq 8 ] || fail "expected 8 points"

# Waits until FOLDER/points.jsonl has N lines (or the process ended).
wait_points() {
  for _ in $(seq 1 3000); do
    [ "$(cat "$1/points.jsonl" 2> /dev/null | wc -l)" -ge "$2" ] && return 0
    kill -0 "$3" 2> /dev/null || return 1
    sleep 0.01
  done
  return 1
}

# SIGKILL after 2 points, then a line cut short as a kill inside a write would leave it.
"$clusterlab" sweep "${grid[@]}" --out killed > /dev/null 2>&1 &
pid=$!
wait_points killed 2 "$pid" || fail "the sweep to kill ended before 2 points"
kill -KILL "$pid"; wait "$pid" 2> /dev/null
kept=$(wc -l < killed/points.jsonl)
[ "$kept" -lt 8 ] || fail "the killed sweep had finished"
printf '{"scene":"terrain","method":"clu' >> killed/points.jsonl
"$clusterlab" sweep "${grid[@]}" --out killed > /dev/null 2>&1 && fail "a sweep folder was reused without --resume"
"$clusterlab" sweep "${grid[@]}" --resume --out killed > resumed.txt 2> resumed.err || fail "--resume failed: $(cat resumed.err)"
grep -q "last line was cut short" resumed.err || fail "no warning about the cut-off line"
grep -q "$((8 - kept)) points measured" resumed.txt || fail "--resume did not measure exactly the $((8 - kept)) missing points"
jq -cS "$strip" killed/points.jsonl | diff - whole.records > killed.diff || fail "killed and resumed differs: $(head -c 600 killed.diff)"

# SIGINT after 1 point: exit 130, one line saying what was kept, whole lines only.
"$clusterlab" sweep "${grid[@]}" --out interrupted > /dev/null 2> interrupted.err &
pid=$!
wait_points interrupted 1 "$pid" || fail "the sweep to interrupt ended before 1 point"
kill -INT "$pid"; wait "$pid"; rc=$?
[ "$rc" -eq 130 ] || fail "exit code $rc after SIGINT, expected 130"
grep -q "interrupted by SIGINT; [0-9]* of 8 points kept in interrupted/points.jsonl (--resume continues)" interrupted.err \
  || fail "no message: $(cat interrupted.err)"
jq -c . interrupted/points.jsonl > /dev/null || fail "an interrupted sweep left a damaged line"
"$clusterlab" sweep "${grid[@]}" --resume --out interrupted > /dev/null || fail "--resume after SIGINT failed"
jq -cS "$strip" interrupted/points.jsonl | diff - whole.records > /dev/null || fail "interrupted and resumed differs"

# A different grid in the same folder is refused.
"$clusterlab" sweep "${grid[@]/0,1/0,2}" --resume --out whole 2> other.err && fail "--resume took another grid"
grep -q "is a sweep of another grid" other.err || fail "no reason given: $(cat other.err)"
"$clusterlab" sweep "${grid[@]}" --shard 1/2 --resume --out whole 2> shard.err && fail "--resume took another shard"
grep -q "is shard 0/1, not 1/2" shard.err || fail "no reason given: $(cat shard.err)"
"$clusterlab" sweep "${grid[@]}" 2> noout.err && fail "a sweep without --out was accepted"
grep -q "sweep needs --out DIR" noout.err || fail "no reason given: $(cat noout.err)"
mkdir -p notasweep && touch notasweep/file
"$clusterlab" sweep "${grid[@]}" --resume --out notasweep 2> notasweep.err && fail "a non-sweep folder was taken"
grep -q "not empty and not a sweep folder" notasweep.err || fail "no reason given: $(cat notasweep.err)"
echo "sweep_resume: killed, interrupted and resumed sweeps equal the uninterrupted one"
