#!/usr/bin/env bash
# A small `clusterlab run` of every built-in scene (as `clusterlab scenes`
# lists them) and of every shared scene present (../shared/scenes/*.glb,
# skipped with a message when absent): a few thousand triangles, tiny images,
# one AO ray, every method. In the sanitizer build this is the command itself
# under ASan+UBSan. Each run must succeed and write run.json.
#   every_scene_small.sh CLUSTERLAB WORKDIR [SHARED_SCENES_FOLDER]
set -uo pipefail
clusterlab=$1 work=$2
shared=${3:-$(dirname "$0")/../../../shared/scenes}
rm -rf "$work" && mkdir -p "$work" || exit 1
small=(--width 24 --height 16 --ao-samples 1 --views 1 --method clusterlib,index,morton,random,meshopt,flat)
failed=0
run() {
  local name=$1
  shift
  if "$clusterlab" run "$@" "${small[@]}" --out "$work/$name" > "$work/$name.log" 2>&1 && [ -s "$work/$name/run.json" ]; then
    echo "ok: $name"
  else
    echo "FAILED: $name"; cat "$work/$name.log"; failed=1
  fi
}
scenes=$("$clusterlab" scenes | awk '{print $1}')
[ -n "$scenes" ] || { echo "clusterlab scenes listed nothing"; exit 1; }
for scene in $scenes; do
  run "$scene" --scene "$scene" --triangles 3000
done
if compgen -G "$shared/*.glb" > /dev/null; then
  for file in "$shared"/*.glb; do
    run "$(basename "$file" .glb)" --scene "$file"
  done
else
  echo "skipping the shared scenes: none in $shared"
fi
exit $failed
