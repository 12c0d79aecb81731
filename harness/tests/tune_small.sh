#!/usr/bin/env bash
# clusterlab tune on a small built-in scene: the folder holds points.jsonl
# (one line per point and baseline), tune.json with the default as its first
# point, a best no worse than it and the verification of the best in time, summary.txt with a pasteable command,
# and, when matplotlib is there, the pictures and plots.json; a second tune
# into the same folder replaces it; a bad option is one line and exit 1.
set -euo pipefail
clusterlab=$1 out=$2
rm -rf "$out"
"$clusterlab" tune --scene city --triangles 3000 --width 48 --height 36 --ao-samples 2 --budget 12 --threads 2 \
  --out "$out" > "$out.log"
for f in points.jsonl tune.json summary.txt; do test -s "$out/$f" || { echo "tune_small: no $f"; exit 1; }; done
/usr/bin/python3 - "$out" <<'PY'
import json, sys
folder = sys.argv[1]
tune = json.load(open(f"{folder}/tune.json"))
lines = [json.loads(l) for l in open(f"{folder}/points.jsonl")]
assert tune["tool"] == "clusterlab" and tune["kind"] == "tune", tune.get("kind")
assert len(tune["points"]) == 12, len(tune["points"])
assert len(lines) == 12 + 3, len(lines)
assert [l["method"] for l in lines[-3:]] == ["morton", "index", "meshopt"]
assert tune["metric"] == "cost_ratio_ao", tune["metric"]
v = tune["verification"]
assert v["max_rounds"] == 40, v
if tune["best"]["index"] != 0:
    s = v["scenes"][0]
    n = v["rounds"]
    assert 1 <= n <= 40, v
    assert s["ao_ratio"]["default"]["n"] == n and s["ao_ratio"]["best"]["n"] == n, s
    assert s["ao_ratio"]["verdict"] in ("faster", "slower", "no difference", "cannot tell"), s
    assert s["ao_ratio"]["wins"] + s["ao_ratio"]["losses"] + s["ao_ratio"]["ties"] == n, s
    assert (v["stopped"] == "decided") == s["ao_ratio"]["decided"], v
    assert v["decision"] in ("take the best", "keep the default", "cannot tell"), v
    assert v["decided_on"] == "AO", v
else:
    assert v["note"], v
for p in tune["points"]:
    assert p["scenes"]["city"]["clustering_seconds"] > 0, p
assert abs(tune["points"][0]["config"]["cost_underfill"] - 0.1) < 1e-6, tune["points"][0]["config"]
assert tune["points"][0]["score"] == 1.0
assert tune["best"]["score"] <= min(p["score"] for p in tune["points"] if p["round"] == 0)
assert tune["run_commands"][0].startswith("clusterlab run --scene city ")
assert tune["nvcluster_config"].startswith("nvcluster_Config config{")
PY
grep -q "^clusterlab run --scene city " "$out/summary.txt"
grep -q "^verification: " "$out/summary.txt"
grep -q "^decision (AO rays, the objective's): \|^decision: keep the default" "$out/summary.txt" \
  || { echo "tune_small: summary.txt has no decision line"; exit 1; }
if /usr/bin/python3 -c "import matplotlib" 2>/dev/null; then
  test -s "$out/plots.json" && ls "$out"/heatmap-*.png "$out"/pareto-*.png > /dev/null
fi
"$clusterlab" tune --scene city --triangles 3000 --width 48 --height 36 --budget 2 --no-images --out "$out" > "$out.log"
test "$(wc -l < "$out/points.jsonl")" -eq 5 || { echo "tune_small: the second tune did not replace the folder"; exit 1; }
if "$clusterlab" tune --scene city --budget 0 --out "$out.bad" 2> "$out.err"; then echo "tune_small: --budget 0 accepted"; exit 1; fi
grep -qx "clusterlab: --budget must be 1 to 10000 (got 0)" "$out.err"
test ! -e "$out.bad"
echo "tune_small: ok"
