#!/usr/bin/env bash
# Configures and builds one of the project's builds:
#   scripts/build.sh release   Release, everything (library, harness, bench, tests) -> build/release
#   scripts/build.sh sanitize  ASan+UBSan, library and its tests (the scene tests too) -> build/sanitize
# Warnings are errors in both.
set -euo pipefail
cd "$(dirname "$0")/.."
kind=${1:-release}
case "$kind" in
  release)  flags=(-DCMAKE_BUILD_TYPE=Release) ;;
  sanitize) flags=(-DCMAKE_BUILD_TYPE=RelWithDebInfo -DCLUSTERLAB_SANITIZE=ON
                   -DCLUSTERLAB_BUILD_HARNESS=OFF -DCLUSTERLAB_BUILD_BENCH=OFF -DCLUSTERLAB_BUILD_SCENE_TESTS=ON) ;;
  *) echo "usage: scripts/build.sh release|sanitize" >&2; exit 2 ;;
esac
cmake -S . -B "build/$kind" -G Ninja -DCLUSTERLAB_WERROR=ON "${flags[@]}" > "build-$kind.log" 2>&1 \
  || { cat "build-$kind.log"; exit 1; }
cmake --build "build/$kind" >> "build-$kind.log" 2>&1 || { tail -50 "build-$kind.log"; exit 1; }
rm -f "build-$kind.log"
