#!/usr/bin/env bash
# ctest: the gate on a fork without ../shared/scenes compares the built-in
# cases, lists the shared references as allowed to be missing and passes
# (exit 0).
set -uo pipefail
out=$1
cd "$(dirname "$0")/../.."
CLUSTERLAB_SHARED_SCENES=/nonexistent GATE_OUT="$out" CLUSTERLAB="$2" bash scripts/gate.sh | tee "$out.txt"
status=${PIPESTATUS[0]}
[ "$status" = 0 ] || { echo "gate_without_shared: gate exited $status, not 0" >&2; exit 1; }
if [ -e ../shared/scenes/bunny.glb ]; then
  grep -q '^only in BASE (allowed by --allow-missing): bunny ' "$out.txt" || { echo "gate_without_shared: bunny not listed as skipped" >&2; exit 1; }
fi
