#!/usr/bin/env bash
# The regression gate: runs the reference cases (scripts/reference-cases.sh)
# fresh into a temporary folder and compares them with results/reference.
# Exit 0 nothing regressed, 1 a gated metric got worse, 2 unusable input.
# GATE_OUT=DIR keeps the fresh runs (with their comparison.png sheets),
# compare.json and gate.md there (CI uploads them); otherwise they go to a
# temporary folder.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/reference-cases.sh
clusterlab=${CLUSTERLAB:-build/release/harness/clusterlab}
[ -x "$clusterlab" ] || bash scripts/build.sh release
out=${GATE_OUT:-$(mktemp -d)}
rm -rf "$out/runs"
mkdir -p "$out"
start=$SECONDS
run_reference_cases "$clusterlab" "$out/runs" "$REFERENCE_THREADS" images
status=0
# Without the shared scenes (a fork) their reference cases cannot run: they
# are listed as allowed to be missing; otherwise every reference point must
# be measured again.
allow=()
compgen -G "$REFERENCE_SHARED_DIR/*.glb" > /dev/null || allow=(--allow-missing)
"$clusterlab" compare results/reference "$out/runs" "${allow[@]}" --json "$out/compare.json" --markdown "$out/gate.md" || status=$?
echo "gate: $((SECONDS - start)) s, exit $status; compare.json and gate.md in $out"
exit "$status"
