#!/usr/bin/env bash
# Everything a fresh Debian 12 machine needs to run all tests: dependencies,
# the release build and its tests, the library alone and its tests, then the
# ASan+UBSan build and its tests, then the ThreadSanitizer build and the
# parallel tests.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
echo "== release build and tests"
bash scripts/build.sh release
ctest --test-dir build/release --output-on-failure --timeout 900
echo "== clusterlib alone (no harness dependencies) and its tests"
bash scripts/build.sh library
ctest --test-dir build/library --output-on-failure --timeout 900
echo "== ASan+UBSan build and every test (library, scenes, harness, the command)"
bash scripts/build.sh sanitize
ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build/sanitize --output-on-failure --timeout 1800
echo "== ThreadSanitizer build: the canary, the parallel tests and a two-thread run"
bash scripts/build.sh tsan
bash scripts/tsan-tests.sh
