#!/usr/bin/env bash
# ctest: --up: a value other than x, y or z is refused with the choices; z is recorded in settings.up, and
# its top view looks down -z.
#   up_axis.sh CLUSTERLAB WORKDIR
set -uo pipefail
out=$2/run_up; rm -rf "$out" "$out-bad"
err=$("$1" run --scene foliage --triangles 2000 --width 16 --height 12 --no-images --up w --out "$out-bad" 2>&1)
[ $? -ne 0 ] && [[ $err == *"--up 'w': x, y or z"* ]] && [ ! -e "$out-bad" ] || { echo "refusal: $err"; exit 1; }
"$1" run --scene foliage --triangles 2000 --width 16 --height 12 --no-images --up z --out "$out" > /dev/null || exit 1
/usr/bin/python3 -c "
import json, sys
s = json.load(open(sys.argv[1]))['settings']
top = s['cameras'][2]
forward = [t - e for t, e in zip(top['target'], top['eye'])]
assert s['up'] == 'z', s['up']
assert forward[2] < -0.999 * sum(f * f for f in forward) ** 0.5, forward
" "$out/run.json" || exit 1
