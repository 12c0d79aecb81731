#!/usr/bin/env bash
# Regenerates results/reference/ (the regression gate's reference): one
# `clusterlab run` per case of scripts/reference-cases.sh, each folder's
# run.json (environment included) and summary.txt. Commit the result with a
# message that says why the numbers were meant to change.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/reference-cases.sh
clusterlab=${CLUSTERLAB:-build/release/harness/clusterlab}
[ -x "$clusterlab" ] || bash scripts/build.sh release
start=$SECONDS
rm -rf results/reference
run_reference_cases "$clusterlab" results/reference
echo "make-reference: $(reference_cases | wc -l) cases in results/reference, $((SECONDS - start)) s"
