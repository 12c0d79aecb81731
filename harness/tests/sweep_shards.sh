#!/usr/bin/env bash
# ctest: a sweep in 3 shards run through GNU parallel and merged is the
# unsharded sweep, record by record (timing fields aside); merge refuses a
# missing shard, a duplicated one, shards of two grids, an incomplete shard
# and a damaged record; warns of shards measured in different environments
# and correlates them apart; a merged sweep is gate-comparable (compare exits 0)
# and `sweep --resume` on it measures nothing and makes the sheets.
#   sweep_shards.sh CLUSTERLAB WORKDIR
set -uo pipefail
clusterlab=$1 work=$2
fail() { echo "sweep_shards: $*" >&2; exit 1; }
command -v parallel > /dev/null || fail "GNU parallel is not installed (scripts/install-deps.sh)"
command -v jq > /dev/null || fail "jq is not installed (scripts/install-deps.sh)"
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1

grid=(--scene terrain,city --triangles 3000 --width 32 --height 24 --ao-samples 2 --threads 1
      --method clusterlib,morton --underfill 0,0.5 --overlap 0,1)
"$clusterlab" sweep "${grid[@]}" --out whole > whole.txt || fail "the unsharded sweep failed"
[ "$(wc -l < whole/points.jsonl)" -eq 10 ] || fail "expected 10 points (2 scenes x (4 clusterlib + 1 morton))"
test -s whole/sheet_terrain_clusterlib.png || fail "no comparison sheet"
# The grid's plots (scripts/plot_sweep.py) when Debian's python3 has matplotlib.
if /usr/bin/python3 -c 'import matplotlib' 2> /dev/null; then
  [ "$(jq '[.plots[]?] | length' whole/plots.json)" -gt 0 ] || fail "the sweep drew no plots"
fi
[ "$(jq -r .status whole/sweep.json)" = complete ] || fail "sweep.json is not complete"
parallel -j 2 "$clusterlab" sweep "${grid[@]}" --no-images --shard {}/3 --out shards/{} '>' shards-{}.txt ::: 0 1 2 \
  || fail "a shard failed under GNU parallel"
"$clusterlab" merge shards/0 shards/1 shards/2 --out merged > merge.txt || fail "merge failed"

# Everything but the timing (and Embree's byte counts, which are not figures of the clustering).
strip='del(.clustering_seconds, .primary_mrays_flat, .ao_mrays_flat, .primary_mrays_two_level,
           .ao_mrays_two_level, .primary_ratio, .ao_ratio, .build, .spread, .estimators, .load)'
jq -cS "$strip" whole/points.jsonl > whole.records
jq -cS "$strip" merged/points.jsonl > merged.records
diff whole.records merged.records > records.diff || fail "merged shards differ from the unsharded sweep: $(head -c 600 records.diff)"
[ "$(jq -cS .grid whole/sweep.json)" = "$(jq -cS .grid merged/sweep.json)" ] || fail "the grids differ"
"$clusterlab" compare whole merged > compare.txt || fail "compare of the sweep and the merged shards did not pass"

# Refusals, one line each, and nothing written.
refuse() {  # EXPECTED-TEXT ARGS...
  local expected=$1; shift
  rm -rf refused
  "$clusterlab" merge "$@" --out refused 2> refusal.txt && fail "merge $* was accepted"
  grep -q "$expected" refusal.txt || fail "merge $*: expected '$expected', got: $(cat refusal.txt)"
  [ "$(wc -l < refusal.txt)" -eq 1 ] || fail "merge $*: more than one line"
  [ ! -e refused ] || fail "merge $* wrote its output"
}
refuse "shard 2/3 is missing" shards/0 shards/1
refuse "shard 1/3 is given twice" shards/0 shards/1 shards/1 shards/2
"$clusterlab" sweep "${grid[@]/0,0.5/0,0.25}" --no-images --shard 1/3 --out other > /dev/null || fail "other grid"
refuse "are shards of different grids" shards/0 other shards/2
cp -r shards/1 incomplete && sed -i '$d' incomplete/points.jsonl
refuse "is incomplete" shards/0 incomplete shards/2
cp -r shards/1 damaged && sed -i '1s/"method"/"methxd"/' damaged/points.jsonl
refuse "damaged record" shards/0 damaged shards/2

# Shards measured on different machines: merge warns, tags each point with
# its environment and correlates them apart.
cp -r shards/1 elsewhere && jq '.environment.cpu = "Another CPU"' shards/1/sweep.json > elsewhere/sweep.json
"$clusterlab" merge shards/0 elsewhere shards/2 --out mixed > mixed.txt || fail "merge of mixed environments failed"
grep -q "measured in 2 environments" mixed.txt || fail "merge did not warn of mixed environments: $(head -3 mixed.txt)"
[ "$(jq -r 'select(.environment_key | startswith("Another CPU")) | .scene' mixed/points.jsonl | wc -l)" -gt 0 ] \
  || fail "no point records its environment"
[ "$(jq '[.correlation[] | select(.environment)] | length' mixed/sweep.json)" -gt 1 ] \
  || fail "the correlations are not per environment"

[ "$(jq '.mixed_environments | length' mixed/sweep.json)" = 2 ] || fail "sweep.json does not record the environments"
# A shard measured by another commit, or with another Embree, is another environment too.
for field in git_commit embree_version; do
  rm -rf "other_$field" && cp -r shards/1 "other_$field"
  jq ".environment.$field = \"0123456789abcdef\"" shards/1/sweep.json > "other_$field/sweep.json"
  "$clusterlab" merge shards/0 "other_$field" shards/2 --out "mixed_$field" > "mixed_$field.txt" \
    || fail "merge of shards of two ${field}s failed"
  grep -q "measured in 2 environments" "mixed_$field.txt" || fail "merge did not warn of two ${field}s"
  jq -e '.mixed_environments | length == 2' "mixed_$field/sweep.json" > /dev/null \
    || fail "sweep.json does not record the two ${field}s"
done

# The merged folder is the unsharded sweep's: --resume finds every point and makes the sheets.
"$clusterlab" sweep "${grid[@]}" --resume --out merged > resumed.txt || fail "sweep --resume on the merged folder failed"
grep -q "points measured" resumed.txt && fail "--resume on a complete folder measured points again"
test -s merged/sheet_city_clusterlib.png || fail "--resume made no sheet"
if /usr/bin/python3 -c 'import matplotlib' 2> /dev/null; then
  test -s merged/plots.json || fail "--resume on the merged folder drew no plots"
fi
jq -cS "$strip" merged/points.jsonl | diff - merged.records > /dev/null || fail "--resume changed the records"
echo "sweep_shards: 3 shards under GNU parallel merge into the unsharded sweep; merge refuses bad sets"
