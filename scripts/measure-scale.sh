#!/usr/bin/env bash
# Peak memory at scale, on the generated terrain: for each triangle count,
# clusterlib alone (bench_clustering: its bytes_per_item counter, the peak heap
# growth of one build over the triangle count, and the process's maximum
# resident set) and the whole harness (`clusterlab run`, one method, a tiny
# image, one AO ray: maximum resident set from /usr/bin/time -v).
#   scripts/measure-scale.sh [BUILD_DIR] [COUNTS]   defaults: build/release "1000000 4000000 10000000"
# Prints a Markdown table. Needs about 4 GB of free memory at 10M.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/release}
counts=${2:-1000000 4000000 10000000}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
rss() { sed -n 's/^\s*Maximum resident set size (kbytes): //p' "$1"; }
echo "| triangles | library bytes/triangle (heap peak) | bench max RSS (MB) | harness max RSS (MB) | harness bytes/triangle (RSS) | harness wall (s) |"
echo "|---|---|---|---|---|---|"
for n in $counts; do
  /usr/bin/time -v "$build/bench/bench_clustering" --mesh="terrain:$n" --threads=2 --benchmark_min_time=0.01 \
    --benchmark_format=json > "$work/bench.json" 2> "$work/bench.time"
  per_item=$(grep -o '"bytes_per_item": [0-9.e+]*' "$work/bench.json" | head -1 | awk '{printf "%.1f", $2}')
  tris=$(grep -o '"triangles": [0-9.e+]*' "$work/bench.json" | head -1 | awk '{printf "%d", $2}')
  /usr/bin/time -v "$build/harness/clusterlab" run --scene terrain --triangles "$n" --method clusterlib \
    --width 16 --height 12 --ao-samples 1 --views 1 --no-images --out "$work/run" > /dev/null 2> "$work/run.time"
  kb=$(rss "$work/run.time")
  wall=$(sed -n 's/^\s*Elapsed (wall clock) time (h:mm:ss or m:ss): //p' "$work/run.time")
  echo "| $tris | $per_item | $(( $(rss "$work/bench.time") / 1024 )) | $((kb / 1024)) | $(awk -v k="$kb" -v t="$tris" 'BEGIN{printf "%.0f", k * 1024 / t}') | $wall |"
  rm -rf "$work/run"
done
