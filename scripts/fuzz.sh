#!/usr/bin/env bash
# Runs each libFuzzer target of build/fuzz (scripts/build.sh fuzz: clang,
# ASan+UBSan) for SECONDS seconds (default 60), starting from the committed
# seeds (harness/fuzz/corpus/NAME, read only) and keeping what it finds in
# build/fuzz/corpus/NAME. A crash, leak, timeout or broken guarantee fails the
# script; the reproducer is build/fuzz/crashes/NAME-crash-... (rerun it with
# `build/fuzz/.../NAME_fuzz FILE`, then make it a regression test).
#   scripts/fuzz.sh [SECONDS] [NAME...]    NAME: clusterlib gltf_glb gltf_text clu points compare_input
# Prints one line per target: executions, executions per second, coverage.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
shift || true
names=("$@")
[ ${#names[@]} -eq 0 ] && names=(clusterlib gltf_glb gltf_text clu points compare_input)
declare -A binary=([clusterlib]=build/fuzz/clusterlib/clusterlib_fuzz [gltf_glb]=build/fuzz/harness/gltf_glb_fuzz
                   [gltf_text]=build/fuzz/harness/gltf_text_fuzz [clu]=build/fuzz/harness/clu_fuzz
                   [points]=build/fuzz/harness/points_fuzz [compare_input]=build/fuzz/harness/compare_input_fuzz)
declare -A dict=([gltf_glb]=harness/fuzz/gltf.dict [gltf_text]=harness/fuzz/gltf.dict)
mkdir -p build/fuzz/crashes
status=0
for name in "${names[@]}"; do
  exe=${binary[$name]:-}
  [ -n "$exe" ] || { echo "fuzz.sh: unknown target '$name' (clusterlib gltf_glb gltf_text clu points compare_input)" >&2; exit 2; }
  [ -x "$exe" ] || { echo "fuzz.sh: $exe is missing: run scripts/build.sh fuzz" >&2; exit 2; }
  work=build/fuzz/corpus/$name
  mkdir -p "$work"
  args=(-max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1
        -artifact_prefix="build/fuzz/crashes/$name-")
  [ -n "${dict[$name]:-}" ] && args+=(-dict="${dict[$name]}")
  log=build/fuzz/$name.log
  if ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
     "$exe" "${args[@]}" "$work" "harness/fuzz/corpus/$name" > "$log" 2>&1; then
    runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
    rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log")
    cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1)
    echo "fuzz $name: $runs runs in ${seconds} s, $rate per second, $cov"
  else
    echo "fuzz $name: FAILED (log: $log)" >&2
    grep -E 'ERROR|guarantee broken|unclear message|Test unit written' "$log" | head -5 >&2 || tail -20 "$log" >&2
    status=1
  fi
done
exit $status
