#!/usr/bin/env bash
# ctest: --export-clusters inside --out: the .clu files land with the folder.
#   export_inside_out.sh CLUSTERLAB OUT
set -euo pipefail
rm -rf "$2"
"$1" run --triangles 2000 --width 32 --height 24 --no-images --method morton --out "$2" --export-clusters "$2/clu"
test -s "$2/clu/morton.clu"
test -s "$2/run.json"
