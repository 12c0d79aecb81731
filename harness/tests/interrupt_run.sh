#!/usr/bin/env bash
# Sends SIGNAL to a running `clusterlab run` once its temporary results
# folder exists (the handler is in place by then) and checks the clean stop:
# exit code EXPECTED, the one-line message, no temporary folder left and no
# results folder made.
#   interrupt_run.sh CLUSTERLAB WORKDIR INT|TERM EXPECTED
set -uo pipefail
clusterlab=$1 work=$2 signal=$3 expected=$4
rm -rf "$work" && mkdir -p "$work" || exit 1
"$clusterlab" run --triangles 3000000 --width 32 --height 24 --no-images --out "$work/out" 2> "$work/stderr" &
pid=$!
for _ in $(seq 1 600); do
  compgen -G "$work/.out.tmp-*" > /dev/null && break
  sleep 0.01
done
compgen -G "$work/.out.tmp-*" > /dev/null || { echo "no temporary folder appeared"; kill "$pid"; exit 1; }
kill -"$signal" "$pid"
wait "$pid"
rc=$?
cat "$work/stderr"
[ "$rc" -eq "$expected" ] || { echo "exit code $rc, expected $expected"; exit 1; }
grep -q "^clusterlab: interrupted by SIG$signal; no results written$" "$work/stderr" || { echo "no message"; exit 1; }
# Besides warnings (a busy machine is warned about), one line.
[ "$(grep -vc '^clusterlab: warning: ' "$work/stderr")" -eq 1 ] || { echo "more than one line on stderr"; exit 1; }
leftover=$(ls -A "$work" | grep -v '^stderr$')
[ -z "$leftover" ] || { echo "left behind: $leftover"; exit 1; }
echo "clean stop"
