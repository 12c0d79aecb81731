#!/usr/bin/env bash
# The parallel tests under ThreadSanitizer (build/tsan, scripts/build.sh
# tsan): clusterlib's determinism, connectivity and property tests (the
# parallel paths at 1 to 8 threads) and a small `clusterlab run` on two threads
# (parallel clustering, Embree builds and TBB-parallel tracing). A data race
# report fails it. scripts/tsan.supp lists the reports that come from
# uninstrumented libraries (TBB, Embree), each with why, and
# common/tsan_sync.hpp tells TSan the order TBB gives at our task boundaries.
# First the canary: with those edges and suppressions, a race between two of
# our own tasks must still be reported, and a correct fork and join must not.
set -euo pipefail
cd "$(dirname "$0")/.."
# history_size=7 (TSan's largest): with the default, the stack of an access
# made long before the report cannot be restored, and a report on TBB's own
# wait and tree nodes (suppressed by their frames in tsan.supp) then comes
# with no frames to match and fails the run.
supp="suppressions=$PWD/scripts/tsan.supp second_deadlock_stack=1 history_size=7"
for racy in sibling-tasks sibling-chunks; do
  set +e
  report=$(TSAN_OPTIONS="$supp exitcode=66" build/tsan/clusterlib/tests/tsan_canary "$racy" 2>&1)
  rc=$?
  set -e
  if [ "$rc" != 66 ] || ! grep -q 'data race.*tsan_canary.cpp' <<< "$report"; then
    echo "tsan: the canary's race ($racy) was not reported (exit $rc):" >&2
    echo "$report" >&2
    exit 1
  fi
done
TSAN_OPTIONS="$supp halt_on_error=1" build/tsan/clusterlib/tests/tsan_canary fork-join > /dev/null
echo "tsan: canary races reported, the correct fork and join clean"

export TSAN_OPTIONS="$supp halt_on_error=1"
ctest --test-dir build/tsan --output-on-failure --timeout 1800 \
  -R '^(Determinism\.|Connectivity\.|Properties\.GeneratedInputs|VertexLimit\.)'
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
build/tsan/harness/clusterlab run --scene city --triangles 20000 --width 32 --height 24 --ao-samples 2 --threads 2 \
  --method clusterlib,morton,meshopt --out "$out/run" > /dev/null
echo "tsan: the parallel tests and a two-thread run passed"
