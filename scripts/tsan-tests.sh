#!/usr/bin/env bash
# The parallel tests under ThreadSanitizer (build/tsan, scripts/build.sh
# tsan): clusterlib's determinism, connectivity and property tests (the
# parallel paths at 1 to 8 threads) and a small `clusterlab run` on two threads
# (parallel clustering, Embree builds and TBB-parallel tracing). A data race
# report fails it. scripts/tsan.supp lists the reports that come from
# uninstrumented libraries (TBB, Embree), each with why.
set -euo pipefail
cd "$(dirname "$0")/.."
export TSAN_OPTIONS="suppressions=$PWD/scripts/tsan.supp halt_on_error=1 second_deadlock_stack=1"
ctest --test-dir build/tsan --output-on-failure --timeout 1800 \
  -R '^(Determinism\.|Connectivity\.|Properties\.GeneratedInputs|VertexLimit\.)'
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
build/tsan/harness/clusterlab run --scene city --triangles 20000 --width 32 --height 24 --ao-samples 2 --threads 2 \
  --method clusterlib,morton,meshopt --out "$out/run" > /dev/null
echo "tsan: the parallel tests and a two-thread run passed"
