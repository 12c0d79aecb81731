#!/usr/bin/env bash
# The test command.
#   bash scripts/run-tests.sh        dependencies, the release build and every
#                                    test that needs no sanitizer build
#                                    (ctest -j2): the answer a contributor waits for
#   bash scripts/run-tests.sh --all  that, then the library alone and its tests,
#                                    the build without OpenImageIO and its tests,
#                                    the ASan+UBSan build and every test, and the
#                                    ThreadSanitizer build with the parallel tests
#                                    (what CI runs, .ci/run)
# Tests that must not share the machine are marked RUN_SERIAL in their
# CMakeLists.txt; ctest runs them alone.
set -euo pipefail
cd "$(dirname "$0")/.."
all=0
case "${1:-}" in
  "") ;;
  --all) all=1 ;;
  *) echo "usage: scripts/run-tests.sh [--all]" >&2; exit 2 ;;
esac
jobs=$(nproc 2>/dev/null || echo 2)
bash scripts/install-deps.sh
echo "== the floor plan of harness/src"
/usr/bin/python3 scripts/check-includes.py
/usr/bin/python3 scripts/check-layout.py
echo "== release build and tests"
bash scripts/build.sh release
ctest --test-dir build/release --output-on-failure --timeout 900 -j"$jobs"
[ "$all" = 1 ] || exit 0
echo "== clusterlib alone (no harness dependencies) and its tests"
bash scripts/build.sh library
ctest --test-dir build/library --output-on-failure --timeout 900 -j"$jobs"
echo "== without OpenImageIO: the --no-images-only command and its tests"
bash scripts/build.sh noimages
ctest --test-dir build/noimages --output-on-failure --timeout 900 -j"$jobs"
echo "== ASan+UBSan build and every test (library, scenes, harness, the command, the Python module)"
bash scripts/build.sh sanitize
ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build/sanitize --output-on-failure --timeout 1800 -j"$jobs"
echo "== ThreadSanitizer build: the canary, the parallel tests and a two-thread run"
bash scripts/build.sh tsan
bash scripts/tsan-tests.sh
