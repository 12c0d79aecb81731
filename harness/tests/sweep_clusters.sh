#!/usr/bin/env bash
# ctest: --clusters NAME=FILE in a sweep is one point per scene, named NAME
# with the file's hash as its config, beside the grid's points; two shards
# merge with it (merge reads the hash from the grid, not the file); resuming
# after the file changed is refused (another grid); and compare matches the
# point with the same file's point of a plain run.
#   sweep_clusters.sh CLUSTERLAB WORKDIR
set -uo pipefail
clusterlab=$1 work=$2
fail() { echo "sweep_clusters: $*" >&2; exit 1; }
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
small=(--scene foliage --triangles 3000 --width 32 --height 24 --ao-samples 2 --threads 1 --no-images)
"$clusterlab" run "${small[@]}" --method clusterlib,random --export-clusters clu --out made > /dev/null ||
  fail "the run that makes the files failed"
grid=("${small[@]}" --method clusterlib --underfill 0,1 --clusters mine=clu/random.clu)
"$clusterlab" sweep "${grid[@]}" --out whole > whole.txt || fail "the sweep failed"
[ "$(wc -l < whole/points.jsonl)" -eq 3 ] || fail "expected 3 points (2 clusterlib + mine)"
[ "$(jq -r 'select(.method == "mine") | .config.clusters_hash' whole/points.jsonl)" = \
  "$(jq -r '.grid.clusters[0].hash' whole/sweep.json)" ] || fail "mine's hash is not the grid's"
[ "$(jq -r 'select(.method == "mine") | .source' whole/points.jsonl)" = clu/random.clu ] || fail "no source"
for s in 0 1; do "$clusterlab" sweep "${grid[@]}" --shard $s/2 --out shard$s > /dev/null || fail "shard $s failed"; done
mv clu clu-away  # merge needs the grid, not the file
"$clusterlab" merge shard0 shard1 --out merged > /dev/null || fail "merge failed"
mv clu-away clu
[ "$(wc -l < merged/points.jsonl)" -eq 3 ] || fail "the merged sweep lost a point"
# The same clustering in a plain run matches the sweep's point in compare.
"$clusterlab" run "${small[@]}" --clusters mine=clu/random.clu --out single > /dev/null || fail "the run failed"
"$clusterlab" compare whole single > compare.txt
grep -q "1 point(s) matched" compare.txt || { cat compare.txt; fail "compare did not match mine"; }
# Another file under the name is another grid: --resume refuses it.
cp clu/clusterlib.clu clu/random.clu
if "$clusterlab" sweep "${grid[@]}" --out whole --resume > resume.txt 2>&1; then fail "resume took a changed file"; fi
grep -q "grid" resume.txt || { cat resume.txt; fail "resume's refusal does not name the grid"; }
exit 0
