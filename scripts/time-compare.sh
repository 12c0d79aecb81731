#!/usr/bin/env bash
# How compare's time grows with the number of points (it must grow
# linearly: a quadratic match took 68 s for 5,000 points against themselves). Makes one real
# record with a tiny sweep, writes POINTS copies of it with distinct configs
# (max_size 1..POINTS) as a points.jsonl, and times `clusterlab compare` of
# that file against itself, REPEATS times; prints each time, then the median.
#   scripts/time-compare.sh [CLUSTERLAB] [POINTS] [REPEATS]
# defaults: build/release/harness/clusterlab, 70000, 3. Not a test: a
# timing, to run on a quiet machine.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
exe=$(realpath "${1:-$root/build/release/harness/clusterlab}")
points=${2:-70000} repeats=${3:-3}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$exe" sweep --scene terrain --triangles 2000 --method morton --width 16 --height 12 --ao-samples 1 --no-images \
  --out "$work/sweep" > /dev/null 2>&1
/usr/bin/python3 - "$work/sweep/points.jsonl" "$work/points.jsonl" "$points" <<'PY'
import json, sys
record = json.loads(open(sys.argv[1]).readline())
with open(sys.argv[2], "w") as out:
    for k in range(int(sys.argv[3])):
        record["config"] = dict(record["config"], max_size=k + 1)
        out.write(json.dumps(record) + "\n")
PY
echo "time-compare: $points points, $(($(stat -c %s "$work/points.jsonl") >> 20)) MiB, against themselves"
times=()
for ((r = 0; r < repeats; r++)); do
  start=$(date +%s.%N)
  "$exe" compare "$work/points.jsonl" "$work/points.jsonl" > /dev/null
  times+=("$(awk -v a="$start" -v b="$(date +%s.%N)" "BEGIN {print b - a}")")
  echo "  run $((r + 1)): ${times[-1]} s"
done
printf '%s\n' "${times[@]}" | sort -n | awk '{t[NR] = $1} END {printf "time-compare: median %.2f s (min %.2f, max %.2f)\n", t[int((NR + 1) / 2)], t[1], t[NR]}'
