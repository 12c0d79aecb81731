#!/usr/bin/env bash
# Configures and builds one of the project's builds:
#   scripts/build.sh release   Release, everything (library, harness, bench, tests) -> build/release
#   scripts/build.sh sanitize  ASan+UBSan, library, harness and every test but the benchmarks -> build/sanitize
#   scripts/build.sh tsan      ThreadSanitizer: clusterlib's tests and the clusterlab command -> build/tsan
#   scripts/build.sh fuzz      clang, libFuzzer + ASan+UBSan: the fuzz targets alone -> build/fuzz
#   scripts/build.sh library   Release, clusterlib and its tests alone, as a user of the library
#                              builds it: no harness, benchmarks or scene tests -> build/library
#   scripts/build.sh noimages  Release without OpenImageIO (CLUSTERLAB_IMAGES=OFF): the command runs with
#                              --no-images only; its tests, no benchmarks or Python -> build/noimages
# Warnings are errors in all.
set -euo pipefail
cd "$(dirname "$0")/.."
kind=${1:-release}
case "$kind" in
  release)  flags=(-DCMAKE_BUILD_TYPE=Release) ;;
  sanitize) flags=(-DCMAKE_BUILD_TYPE=RelWithDebInfo -DCLUSTERLAB_SANITIZE=ON
                   -DCLUSTERLAB_BUILD_HARNESS=ON -DCLUSTERLAB_BUILD_BENCH=OFF -DCLUSTERLAB_BUILD_SCENE_TESTS=ON) ;;
  tsan)     flags=(-DCMAKE_BUILD_TYPE=RelWithDebInfo -DCLUSTERLAB_TSAN=ON
                   -DCLUSTERLAB_BUILD_HARNESS=ON -DCLUSTERLAB_BUILD_BENCH=OFF -DCLUSTERLAB_BUILD_SCENE_TESTS=OFF) ;;
  fuzz)     flags=(-DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14
                   -DCLUSTERLAB_SANITIZE=ON -DCLUSTERLAB_LIBFUZZER=ON -DCLUSTERLAB_BUILD_TESTS=OFF
                   -DCLUSTERLAB_BUILD_HARNESS=OFF -DCLUSTERLAB_BUILD_BENCH=OFF) ;;
  library)  flags=(-DCMAKE_BUILD_TYPE=Release -DCLUSTERLAB_BUILD_HARNESS=OFF -DCLUSTERLAB_BUILD_BENCH=OFF) ;;
  noimages) flags=(-DCMAKE_BUILD_TYPE=Release -DCLUSTERLAB_IMAGES=OFF -DCLUSTERLAB_BUILD_BENCH=OFF
                   -DCLUSTERLAB_BUILD_PYTHON=OFF) ;;
  *) echo "usage: scripts/build.sh release|sanitize|tsan|fuzz|library|noimages" >&2; exit 2 ;;
esac
cmake -S . -B "build/$kind" -G Ninja -DCLUSTERLAB_WERROR=ON "${flags[@]}" > "build-$kind.log" 2>&1 \
  || { cat "build-$kind.log"; exit 1; }
# The TSan build makes only what scripts/tsan-tests.sh runs.
targets=()
[ "$kind" = tsan ] && targets=(--target clusterlib_tests tsan_canary clusterlab)
cmake --build "build/$kind" "${targets[@]}" >> "build-$kind.log" 2>&1 || { tail -50 "build-$kind.log"; exit 1; }
rm -f "build-$kind.log"
# The command without images must not link OpenImageIO.
if [ "$kind" = noimages ] && ldd "build/$kind/harness/clusterlab" | grep -qi openimageio; then
  echo "build.sh: the noimages build links OpenImageIO:" >&2
  ldd "build/$kind/harness/clusterlab" | grep -i openimageio >&2
  exit 1
fi
# The library alone must not need the harness's dependencies.
if [ "$kind" = library ] && grep -qiE 'embree|openimageio|tinygltf|gltf_loader' "build/$kind/build.ninja"; then
  echo "build.sh: the library-only build uses a harness dependency:" >&2
  grep -oiE '[^ ]*(embree|openimageio|tinygltf|gltf_loader)[^ ]*' "build/$kind/build.ninja" | sort -u | head >&2
  exit 1
fi
