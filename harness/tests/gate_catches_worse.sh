#!/usr/bin/env bash
# ctest: the gate can fail. clusterlib with costOverlap 0 and minClusterSize 1
# (the knobs a broken cost function amounts to) on the reference's terrain
# case, otherwise its flags, compared with the reference by scene and
# method: compare must exit 1 and name the gated metrics that got worse.
set -uo pipefail
clusterlab=$1 out=$2
cd "$(dirname "$0")/../.."
source scripts/reference-cases.sh
rm -rf "$out"
"$clusterlab" run --scene terrain "${REFERENCE_FLAGS[@]}" --method clusterlib --threads "$REFERENCE_THREADS" \
  --no-images --overlap 0 --min-size 1 --out "$out/terrain" > /dev/null || exit 1
"$clusterlab" compare results/reference/terrain "$out" --ignore-config | tee "$out/compare.txt"
status=${PIPESTATUS[0]}
[ "$status" = 1 ] || { echo "gate_catches_worse: compare exited $status, not 1" >&2; exit 1; }
grep -qE '^REGRESSED +(fill|sa_ratio|overlap_ratio|sah_cost_ratio|pierced_per_primary_ray|pierced_per_ao_ray|hit_agreement) .*terrain clusterlib' \
  "$out/compare.txt" || { echo "gate_catches_worse: no gated metric of terrain clusterlib named" >&2; exit 1; }
