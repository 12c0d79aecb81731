#!/usr/bin/env bash
# Proves that a change left behaviour alone: runs the same set of
# `clusterlab run` cases with two builds and compares what must not change.
#   scripts/check-unchanged.sh BEFORE/clusterlab AFTER/clusterlab [WORKDIR]
# For each case it compares run.json without the timing, memory and
# environment fields (cluster counts, fill, histograms, SA, overlap and SAH
# ratios, visits per ray, hit agreement, mean AO, settings, scene) and the
# bytes of every exported .clu file (clusterlib's output, in order).
# The shared scenes (../shared/scenes/*.glb) are used when present.
# Exit 0 when everything is identical, 1 when something differs.
set -euo pipefail
cd "$(dirname "$0")/.."
[ $# -ge 2 ] || { echo "usage: scripts/check-unchanged.sh BEFORE_CLUSTERLAB AFTER_CLUSTERLAB [WORKDIR]" >&2; exit 2; }
before=$(realpath "$1"); after=$(realpath "$2"); work=${3:-$(mktemp -d)}
mkdir -p "$work"

small=(--width 96 --height 72 --views 2 --ao-samples 2 --threads 2 --no-images)
all=clusterlib,index,morton,random,meshopt,flat
cases=(
  "terrain    --scene terrain --triangles 60000 --method $all"
  "city       --scene city --triangles 60000 --method $all --min-size 16 --max-size 64"
  "foliage    --scene foliage --triangles 60000 --method clusterlib,morton --underfill 0.5 --overlap 0.5 --presplit 4096"
  "spheres    --scene spheres --triangles 60000 --method clusterlib,meshopt --max-vertices 64 --adjacency edges"
  "spheres-v  --scene spheres --triangles 60000 --method clusterlib --max-vertices 96 --underfill-vertices 0.5 --adjacency vertices"
  "terrain-p  --scene terrain --triangles 60000 --method clusterlib,morton --packets 4"
  # A clustering read from a .clu file: the one the first case exported.
  "terrain-file --scene terrain --triangles 60000 --clusters $work/before/terrain/clu/morton.clu"
)
for glb in ../shared/scenes/*.glb; do
  [ -e "$glb" ] || { echo "check-unchanged: no shared scenes in ../shared/scenes, built-in scenes only"; break; }
  name=$(basename "$glb" .glb)
  cases+=("$name --scene $glb --method $all --min-size 32 --max-size 128")
  cases+=("$name-edges --scene $glb --method clusterlib --max-vertices 64 --adjacency edges --max-size 128")
done

# What may change from run to run: times, throughput, memory, the machine
# (and the timing protocol's repeat count, which older builds do not record).
filter='import json,sys
def strip(v):
    if isinstance(v, dict):
        return {k: strip(x) for k, x in v.items()
                if not any(t in k for t in ("seconds", "mrays", "bytes", "ratio_time"))
                and k not in ("environment", "command_line", "version", "primary_ratio", "ao_ratio", "images", "source",
                              "spread", "estimators", "load", "repeats")}
    if isinstance(v, list):
        return [strip(x) for x in v]
    return v
print(json.dumps(strip(json.load(open(sys.argv[1]))), indent=1, sort_keys=True))'

status=0
for c in "${cases[@]}"; do
  read -r name args <<< "$c"
  for side in before after; do
    bin=$before; [ $side = after ] && bin=$after
    out="$work/$side/$name"
    rm -rf "$out"
    mkdir -p "$work/$side"
    # shellcheck disable=SC2086
    "$bin" run $args "${small[@]}" --out "$out" --export-clusters "$out/clu" > "$out.log" 2>&1 \
      || { echo "check-unchanged: $side failed on $name:"; tail -5 "$out.log"; status=1; continue 2; }
    /usr/bin/python3 -c "$filter" "$out/run.json" > "$out/deterministic.json"
  done
  same=1
  if ! diff -u "$work/before/$name/deterministic.json" "$work/after/$name/deterministic.json" > "$work/$name.diff"; then
    echo "check-unchanged: $name: run.json differs:"; head -40 "$work/$name.diff"; same=0
  fi
  for clu in "$work/before/$name/clu/"*.clu; do
    cmp -s "$clu" "$work/after/$name/clu/$(basename "$clu")" \
      || { echo "check-unchanged: $name: $(basename "$clu") differs"; same=0; }
  done
  if [ $same -eq 1 ]; then echo "check-unchanged: $name identical"; else status=1; fi
done
if [ $status -eq 0 ]; then echo "check-unchanged: every case identical ($work)"; else echo "check-unchanged: differences found ($work)"; fi
exit $status
