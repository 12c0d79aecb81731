#!/usr/bin/env bash
# ctest: doc/clu-format.md's Python writer, run as the page gives it: its chunks of 64 measure as index's at
# --max-size 64 do, cluster for cluster.
#   clu_python_writer.sh CLUSTERLAB PAGE WORKDIR
set -uo pipefail
out=$3/clu_python; rm -rf "$out"; mkdir -p "$out"
/usr/bin/python3 - "$2" "$out/write_clu.py" <<'PY' || exit 1
import re, sys
page = open(sys.argv[1]).read()
blocks = re.findall(r"```python\n(.*?)```", page, re.S)
assert len(blocks) == 1, "one python block"
assert len(blocks[0].splitlines()) <= 25, "a short example"
open(sys.argv[2], "w").write(blocks[0])
PY
"$1" run --scene foliage --triangles 3000 --width 32 --height 24 --no-images --method flat --out "$out/count" > /dev/null || exit 1
n=$(/usr/bin/python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['scene']['triangles'])" "$out/count/run.json")
/usr/bin/python3 "$out/write_clu.py" "$n" "$out/mine.clu" || exit 1
"$1" run --scene foliage --triangles 3000 --width 32 --height 24 --no-images --method index --max-size 64 \
  --clusters "mine=$out/mine.clu" --out "$out/run" > /dev/null || exit 1
/usr/bin/python3 -c "
import json, sys
m = json.load(open(sys.argv[1]))['methods']
assert [x['method'] for x in m] == ['index', 'mine'], m
for key in ('cluster_count', 'pierced_per_primary_ray', 'pierced_per_ao_ray', 'cost_ratio_primary'):
  assert m[0][key] == m[1][key], (key, m[0][key], m[1][key])
assert m[1]['config']['clusters_hash'].startswith('fnv1a64:'), m[1]['config']
" "$out/run/run.json" || exit 1
