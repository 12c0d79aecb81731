#!/usr/bin/env bash
# ctest: the build without OpenImageIO (scripts/build.sh noimages): a run that asks for images is refused
# with the reason before any work, nothing written; with --no-images it runs; --version says so; the
# command links no OpenImageIO.
#   images_not_built.sh CLUSTERLAB WORKDIR
set -uo pipefail
out=$2/run_noimages; rm -rf "$out" "$out-refused"
err=$("$1" run --triangles 2000 --width 16 --height 12 --out "$out-refused" 2>&1)
[ $? -eq 1 ] && [[ $err == *"built without OpenImageIO"*"pass --no-images"* ]] && [ ! -e "$out-refused" ] \
  || { echo "refusal: $err"; exit 1; }
err=$("$1" sweep --triangles 2000 --width 16 --height 12 --underfill 0,1 --out "$out-refused" 2>&1)
[ $? -eq 1 ] && [[ $err == *"built without OpenImageIO"* ]] && [ ! -e "$out-refused" ] \
  || { echo "sweep refusal: $err"; exit 1; }
"$1" run --triangles 2000 --width 16 --height 12 --no-images --out "$out" > /dev/null || exit 1
[ -s "$out/run.json" ] && [ -s "$out/clusterlib_clusters.csv" ] && ! ls "$out"/*.png 2> /dev/null || exit 1
"$1" --version | grep -q "without OpenImageIO" || { echo "--version does not say so"; exit 1; }
! ldd "$1" | grep -i openimageio
