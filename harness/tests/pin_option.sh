#!/usr/bin/env bash
# ctest: --pin: a CPU the process may not use is refused with the reason, exit 1, nothing written (run and
# sweep), alone or beside a usable one; a pin to CPU 0 runs and records it.
#   pin_option.sh CLUSTERLAB WORKDIR
set -uo pipefail
out=$2/run_pin; rm -rf "$out" "$out-bad"
err=$("$1" run --scene foliage --triangles 2000 --width 16 --height 12 --no-images --pin 1023 --out "$out-bad" 2>&1)
[ $? -eq 1 ] && [[ $err == *"--pin 1023: CPU(s) 1023 are not ones this process may use"* ]] && [ ! -e "$out-bad" ] || { echo "refusal: $err"; exit 1; }
err=$("$1" sweep --scene foliage --triangles 2000 --width 16 --height 12 --no-images --underfill 0,1 --pin 1023 --out "$out-bad" 2>&1)
[ $? -eq 1 ] && [[ $err == *"--pin 1023: CPU(s) 1023 are not ones this process may use"* ]] && [ ! -e "$out-bad" ] || { echo "sweep refusal: $err"; exit 1; }
err=$("$1" run --scene foliage --triangles 2000 --width 16 --height 12 --no-images --pin 0,1023 --out "$out-bad" 2>&1)
[ $? -eq 1 ] && [[ $err == *"--pin 0,1023: CPU(s) 1023 are not ones"* ]] && [ ! -e "$out-bad" ] || { echo "mixed refusal: $err"; exit 1; }
"$1" run --scene foliage --triangles 2000 --width 16 --height 12 --no-images --pin 0 --out "$out" > /dev/null || exit 1
grep -q '"cpus": "0"' "$out/run.json" || { echo "run.json does not record cpus 0"; exit 1; }
