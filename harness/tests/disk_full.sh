#!/usr/bin/env bash
# ctest: a full disk is an error, never a success. On a small tmpfs filled
# to a few KB free, `clusterlab run`, `sweep` and `tune` (with images) must
# exit 1 with a line naming the file that could not be written, and run and
# tune must leave no folder (neither the results nor their temporary
# folder); a sweep keeps what it wrote but never says "complete".
# Needs root and mount(2) (CI has both); skipped (exit 77) otherwise.
#   disk_full.sh CLUSTERLAB WORK_FOLDER
set -uo pipefail
exe=$(realpath "$1") work=$2
mkdir -p "$work" || exit 1
full=$work/full
mkdir -p "$full"
if ! mount -t tmpfs -o size=2m tmpfs "$full" 2> /dev/null; then
  echo "disk_full: skipped: cannot mount a tmpfs here (needs root and mount permission)"
  exit 77
fi
trap 'umount "$full"' EXIT
status=0
small=(--triangles 3000 --width 64 --height 48 --ao-samples 2 --threads 1)
# fill FREE_KB: the file system full but for about FREE_KB.
fill() {
  rm -rf "${full:?}"/*  "$full"/.[!.]* 2> /dev/null
  head -c $((3 << 20)) /dev/zero > "$full/filler" 2> /dev/null
  [ "$1" -gt 0 ] && truncate -s -$(($1 * 1024)) "$full/filler"
  true
}
# expect_failure LABEL FOLDER_GLOB COMMAND...: exit 1, one clear line, and no folder FOLDER_GLOB left.
expect_failure() {
  local label=$1 leftover=$2
  shift 2
  "$@" > "$work/out.txt" 2> "$work/err.txt" < /dev/null
  local code=$?
  local message
  message=$(grep -v 'warning:' "$work/err.txt" | grep . | tail -1)
  if [ "$code" != 1 ]; then
    echo "disk_full: $label exited $code, not 1: $message" >&2
    status=1
  elif ! grep -q "No space left on device\|cannot write\|could not write" <<< "$message"; then
    echo "disk_full: $label: the message does not say what failed: $message" >&2
    status=1
  else
    echo "disk_full: $label: exit 1: $message"
  fi
  if [ -n "$leftover" ] && compgen -G "$full/$leftover" > /dev/null; then
    echo "disk_full: $label left $(compgen -G "$full/$leftover" | tr '\n' ' ')" >&2
    status=1
  fi
}
for free in 0 24 160; do
  fill $free
  expect_failure "run, ${free} KB free" "*run*" "$exe" run "${small[@]}" --method morton --out "$full/run"
  fill $free
  expect_failure "tune, ${free} KB free" "*tune*" "$exe" tune --scene terrain --budget 2 "${small[@]}" --out "$full/tune"
  fill $free
  expect_failure "sweep, ${free} KB free" "" "$exe" sweep --scene terrain --method morton --max-size 64,128 "${small[@]}" \
    --out "$full/sweep"
  if grep -qs '"status": "complete"' "$full/sweep/sweep.json"; then
    echo "disk_full: sweep, ${free} KB free: sweep.json says complete" >&2
    status=1
  fi
done
exit $status
