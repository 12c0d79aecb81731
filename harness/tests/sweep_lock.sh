#!/usr/bin/env bash
# ctest: one writer per sweep folder. A second `sweep --resume` on a folder
# a running sweep writes is refused at once, naming the holder's PID, and
# leaves the first sweep's points alone; once the first is gone (killed,
# so its lock was never released by hand) --resume takes the folder.
#   sweep_lock.sh CLUSTERLAB WORK_FOLDER
set -uo pipefail
exe=$(realpath "$1") work=$2
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
args=(--scene terrain --triangles 20000 --method morton,index,random --max-size 32,48,64,96,128,192,256
      --width 64 --height 48 --ao-samples 2 --no-images --threads 1 --out sweep)
"$exe" sweep "${args[@]}" > first.txt 2>&1 &
first=$!
# Wait for the first sweep to hold the folder (its PID in the lock file).
for _ in $(seq 200); do
  [ "$(cat sweep/.lock 2>/dev/null)" = "$first" ] && break
  sleep 0.05
done
[ "$(cat sweep/.lock 2>/dev/null)" = "$first" ] || { echo "sweep_lock: the first sweep never took the lock" >&2; kill $first; exit 1; }
start=$SECONDS
"$exe" sweep "${args[@]}" --resume > second.txt 2>&1
code=$?
if ! kill -0 $first 2>/dev/null; then
  echo "sweep_lock: the first sweep ended before the second was tried; make the grid larger" >&2
  exit 1
fi
kill -9 $first
wait $first 2>/dev/null
cat second.txt
[ "$code" = 1 ] || { echo "sweep_lock: the second writer exited $code, not 1" >&2; exit 1; }
grep -q "is being written by another clusterlab (PID $first)" second.txt \
  || { echo "sweep_lock: the refusal does not name the holder" >&2; exit 1; }
[ $((SECONDS - start)) -le 5 ] || { echo "sweep_lock: the refusal took more than 5 s" >&2; exit 1; }
# The holder is gone: the folder is free again, and resuming keeps every point.
"$exe" sweep "${args[@]}" --resume > third.txt 2>&1 || { cat third.txt; echo "sweep_lock: --resume after the kill failed" >&2; exit 1; }
points=$(grep -c . sweep/points.jsonl)
[ "$points" = 21 ] || { echo "sweep_lock: $points records, expected 21 (3 methods x 7 sizes)" >&2; exit 1; }
echo "sweep_lock: the second writer was refused; the resumed sweep holds $points points"
