#!/usr/bin/env bash
# Rewrites the seed corpus of every fuzz target (harness/fuzz/corpus/) with
# make_fuzz_seeds from the fuzz build (scripts/build.sh fuzz): small valid
# inputs of each layout the readers accept. Commit the result.
set -euo pipefail
cd "$(dirname "$0")/.."
[ -d build/fuzz ] || bash scripts/build.sh fuzz
cmake --build build/fuzz --target make_fuzz_seeds > /dev/null
rm -rf harness/fuzz/corpus
ASAN_OPTIONS=detect_leaks=1 build/fuzz/harness/make_fuzz_seeds harness/fuzz/corpus
du -sh harness/fuzz/corpus
