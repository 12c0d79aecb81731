#!/usr/bin/env bash
# Configures and builds one of the project's builds:
#   scripts/build.sh release   Release, everything (library, harness, bench, tests) -> build/release
#   scripts/build.sh sanitize  ASan+UBSan, library and its tests (the scene tests too) -> build/sanitize
#   scripts/build.sh library   Release, clusterlib and its tests alone, as a user of the library
#                              builds it: no harness, benchmarks or scene tests -> build/library
# Warnings are errors in all.
set -euo pipefail
cd "$(dirname "$0")/.."
kind=${1:-release}
case "$kind" in
  release)  flags=(-DCMAKE_BUILD_TYPE=Release) ;;
  sanitize) flags=(-DCMAKE_BUILD_TYPE=RelWithDebInfo -DCLUSTERLAB_SANITIZE=ON
                   -DCLUSTERLAB_BUILD_HARNESS=OFF -DCLUSTERLAB_BUILD_BENCH=OFF -DCLUSTERLAB_BUILD_SCENE_TESTS=ON) ;;
  library)  flags=(-DCMAKE_BUILD_TYPE=Release -DCLUSTERLAB_BUILD_HARNESS=OFF -DCLUSTERLAB_BUILD_BENCH=OFF) ;;
  *) echo "usage: scripts/build.sh release|sanitize|library" >&2; exit 2 ;;
esac
cmake -S . -B "build/$kind" -G Ninja -DCLUSTERLAB_WERROR=ON "${flags[@]}" > "build-$kind.log" 2>&1 \
  || { cat "build-$kind.log"; exit 1; }
cmake --build "build/$kind" >> "build-$kind.log" 2>&1 || { tail -50 "build-$kind.log"; exit 1; }
rm -f "build-$kind.log"
# The library alone must not need the harness's dependencies.
if [ "$kind" = library ] && grep -qiE 'embree|openimageio|tinygltf|gltf_loader' "build/$kind/build.ninja"; then
  echo "build.sh: the library-only build uses a harness dependency:" >&2
  grep -oiE '[^ ]*(embree|openimageio|tinygltf|gltf_loader)[^ ]*' "build/$kind/build.ninja" | sort -u | head >&2
  exit 1
fi
