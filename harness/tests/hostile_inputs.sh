#!/usr/bin/env bash
# The catalogue of bad inputs: hostile glTF files of every class (sizes that
# wrap, deep nesting, node graphs that are not trees, references tinygltf
# misreads, data outside its buffers, coordinates Embree cannot trace, bad
# URIs and GLB headers), bad .clu files, bad option values, options that
# conflict and paths that are not regular files; then the files the other
# commands read back (sweep folders for merge and --resume, compare's
# inputs and output, replayed run.json files, tune's scene lists) damaged in
# every way we know, and scripts/plot_sweep.py on damaged sweep folders.
# Each runs the command on something small, so a case
# that is accepted is quick, and the script prints a Markdown table: input | exit code | message
# (the first line the command printed on stderr that is not a warning, or
# "(runs)" for accepted ones).
#   harness/tests/hostile_inputs.sh [CLUSTERLAB] [WORK_FOLDER]
# defaults: build/release/harness/clusterlab, a temporary folder (removed).
# Exits 1 if any case ends by a signal (a crash or an abort) or by an exit
# code other than the one its row expects, so it is a test too (ctest
# harness.hostile_inputs, in the release and the sanitizer builds).
set -uo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
exe=$(realpath "${1:-$root/build/release/harness/clusterlab}")
[ -x "$exe" ] || { echo "hostile_inputs.sh: no clusterlab at $exe" >&2; exit 2; }
if [ -n "${2:-}" ]; then work=$2; rm -rf "$work"; mkdir -p "$work"; else work=$(mktemp -d); trap 'rm -rf "$work"' EXIT; fi
cd "$work" || exit 2

# --- the files -------------------------------------------------------------
# Four vertices (x, y in {0, 1}, z = 0) and two u16 triangles: 48 + 12 bytes.
le32() { printf "$(printf '\\%03o\\%03o\\%03o\\%03o' $(($1 & 255)) $(($1 >> 8 & 255)) $(($1 >> 16 & 255)) $(($1 >> 24 & 255)))"; }
f0='\x00\x00\x00\x00' f1='\x00\x00\x80\x3f'
printf "$f0$f0$f0$f1$f0$f0$f0$f1$f0$f1$f1$f0"'\x00\x00\x01\x00\x02\x00\x01\x00\x03\x00\x02\x00' > quad.bin
b64=$(base64 -w0 quad.bin)
BASE='{"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],
"meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1,"mode":4}]}],
"buffers":[{"byteLength":60,"uri":"data:application/octet-stream;base64,'$b64'"}],
"bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":48},{"buffer":0,"byteOffset":48,"byteLength":12}],
"accessors":[{"bufferView":0,"componentType":5126,"count":4,"type":"VEC3"},
{"bufferView":1,"componentType":5123,"count":6,"type":"SCALAR"}]}'
BASE=$(tr -d '\n' <<< "$BASE")
# gltf NAME SED: the base file edited by a sed expression, as NAME.gltf.
gltf() { sed -e "$2" <<< "$BASE" > "$1.gltf"; }
# glb NAME JSON_FILE BIN_FILE [VERSION] [DECLARED_EXTRA]: a GLB container.
glb() {
  local json bin pad
  json=$(cat "$2"); bin=$3
  while [ $(( ${#json} % 4 )) -ne 0 ]; do json+=" "; done
  local total=$((12 + 8 + ${#json} + 8 + $(stat -c %s "$bin") + ${5:-0}))
  { printf glTF; le32 "${4:-2}"; le32 $total; le32 ${#json}; printf JSON; printf %s "$json"
    le32 "$(stat -c %s "$bin")"; printf 'BIN\x00'; cat "$bin"; } > "$1.glb"
}
# The GLB's JSON names the BIN chunk (a buffer without uri).
sed -e 's|,"uri":"[^"]*"||' <<< "$BASE" > glb.json
glb good glb.json quad.bin
glb glb_v1 glb.json quad.bin 1
glb glb_long glb.json quad.bin 2 4096
head -c 14 good.glb > glb_short.glb
{ head -c 16 good.glb; printf 'BIN\x00'; tail -c +21 good.glb; } > glb_not_json.glb
cp good.glb GOOD.GLB
deep=$(printf '[%.0s' $(seq 300))$(printf ']%.0s' $(seq 300))
gltf deep_json "s|\"asset\":{|\"extras\":$deep,\"asset\":{|"
gltf ext_required 's|"asset":{|"extensionsRequired":["EXT_unknown"],"asset":{|'
gltf scene_range 's|"scene":0|"scene":3|'
gltf scene_minus_one 's|"scene":0|"scene":-1|'
gltf mesh_minus_one 's|"nodes":\[{"mesh":0}\]|"nodes":[{"mesh":-1}]|'
gltf mesh_2_32 's|"nodes":\[{"mesh":0}\]|"nodes":[{"mesh":4294967296}]|'
gltf mesh_fraction 's|"nodes":\[{"mesh":0}\]|"nodes":[{"mesh":0.5}]|'
gltf mesh_string 's|"nodes":\[{"mesh":0}\]|"nodes":[{"mesh":"0"}]|'
gltf view_offset_negative 's|"byteOffset":48|"byteOffset":-4|'
gltf count_huge 's|"count":4,|"count":4611686018427387904,|'
gltf count_past_view 's|"count":4,|"count":5,|'
gltf view_past_buffer 's|"byteOffset":48,"byteLength":12|"byteOffset":48,"byteLength":16|'
gltf index_count_4 's|"count":6,|"count":4,|; s|"byteLength":12}|"byteLength":8}|'
gltf stride_small 's|"byteLength":48}|"byteLength":48,"byteStride":4}|'
gltf stride_large 's|"byteLength":48}|"byteLength":48,"byteStride":256}|'
gltf positions_u16 's|"componentType":5126|"componentType":5123|'
gltf sparse 's|"type":"VEC3"}|"type":"VEC3","sparse":{"count":1,"indices":{"bufferView":1,"componentType":5123},"values":{"bufferView":0}}}|'
gltf draco 's|"mode":4}|"mode":4,"extensions":{"KHR_draco_mesh_compression":{"bufferView":0,"attributes":{"POSITION":0}}}}|'
gltf points_only 's|"mode":4|"mode":0|'
gltf root_twice 's|"scenes":\[{"nodes":\[0\]}\]|"scenes":[{"nodes":[0,0]}]|'
gltf two_parents 's|"nodes":\[{"mesh":0}\]|"nodes":[{"children":[1,1]},{"mesh":0}]|'
gltf cycle 's|"nodes":\[{"mesh":0}\]|"nodes":[{"children":[1]},{"children":[0],"mesh":0}]|'
gltf child_range 's|"nodes":\[{"mesh":0}\]|"nodes":[{"mesh":0,"children":[9]}]|'
gltf camera_far 's|"nodes":\[{"mesh":0}\]|"nodes":[{"children":[1]},{"mesh":0},{"camera":0,"translation":[1e30,0,0]}]|; s|"scenes":\[{"nodes":\[0\]}\]|"scenes":[{"nodes":[0,2]}],"cameras":[{"type":"perspective","perspective":{"yfov":0.8,"znear":0.1}}]|'
gltf far_scale 's|"nodes":\[{"mesh":0}\]|"nodes":[{"mesh":0,"scale":[1e30,1e30,1e30]}]|'
gltf huge_scale 's|"nodes":\[{"mesh":0}\]|"nodes":[{"mesh":0,"scale":[1e39,1,1]}]|'
gltf flat_point 's|"nodes":\[{"mesh":0}\]|"nodes":[{"mesh":0,"scale":[0,0,0]}]|'
mkdir -p sub
gltf sub/uri_outside 's|"uri":"[^"]*"|"uri":"../quad.bin"|'  # quad.bin exists, one folder up
gltf uri_missing 's|"uri":"[^"]*"|"uri":"missing.bin"|'
mkdir -p dir.bin
gltf uri_directory 's|"uri":"[^"]*"|"uri":"dir.bin"|'
mkfifo fifo.bin
gltf uri_fifo 's|"uri":"[^"]*"|"uri":"fifo.bin"|'
gltf uri_bad_base64 's|base64,[^"]*"|base64,@@@@"|'
printf '{"asset":{"version":"2.0"},"meshes":[' > truncated.gltf
printf 'hello' > not_json.gltf
: > empty.gltf
mkdir -p a_directory.glb
mkfifo fifo.glb
# The buffer stays in the base file, and a unreferenced far vertex: accepted.
printf "$f0$f0$f0$f1$f0$f0$f0$f1$f0$f1$f1$f0"'\x00\x00\x00\x7f\x00\x00\x00\x00\x00\x00\x00\x00''\x00\x00\x01\x00\x02\x00\x01\x00\x03\x00\x02\x00' > far.bin
gltf far_unreferenced 's|"byteLength":60|"byteLength":72|; s|base64,[^"]*"|base64,'"$(base64 -w0 far.bin)"'"|; s|"byteOffset":0,"byteLength":48|"byteOffset":0,"byteLength":60|; s|"byteOffset":48,"byteLength":12|"byteOffset":60,"byteLength":12|; s|"count":4,|"count":5,|'

# .clu files for the quad (2 triangles).
clu() { { printf CLU1; for v in "$@"; do le32 "$v"; done; } ; }
clu 1 2 0 2 0 1 > good.clu
clu 1 2 0 2 0 0 > clu_duplicate.clu
clu 2 2 0 0 0 2 0 1 > clu_empty_cluster.clu
clu 1 3 0 3 0 1 2 > clu_three_items.clu
clu 1 2 0 2 0 > clu_short.clu
clu 1 2 0 2 0 7 > clu_out_of_range.clu
printf 'CLU2' > clu_no_header.clu
mkdir -p clu_directory.clu
echo x > a_file
mkdir -p not_results && echo x > not_results/keep

# --- the catalogue ---------------------------------------------------------
# case EXPECTED_EXIT LABEL ARGS...: runs `clusterlab run ARGS` and prints a row.
small=(--width 16 --height 12 --ao-samples 1 --no-images)
status=0 n=0
echo "| # | input | exit | message |"
echo "|---|---|---|---|"
# row EXPECTED LABEL COMMAND...: runs COMMAND and prints its row. A case
# that ignores SIGTERM (a FIFO read without O_NONBLOCK) is killed after 5 s
# more and counts as a hang.
row() {
  local expected=$1 label=$2
  shift 2
  timeout -k 5 60 "$@" > stdout.txt 2> stderr.txt < /dev/null
  local code=$?
  local message
  # The first line that is not a warning (a warning alone when nothing else;
  # never the busy-machine one, which depends on what else runs).
  grep -v 'warning: the machine is busy' stderr.txt > stderr_kept.txt
  message=$(grep -v '^$' stderr_kept.txt | grep -v '^clusterlab: warning:' | head -1)
  [ -z "$message" ] && message=$(grep -v '^$' stderr_kept.txt | head -1)
  [ -z "$message" ] && message="(runs; $(grep -c . stdout.txt) lines of output)"
  [ "$code" -eq 0 ] && [ -z "$(grep -v '^$' stderr_kept.txt)" ] && message="(runs)"
  message=${message//$work\//}
  message=${message//|/\\|}
  local mark=""
  if [ "$code" -ge 124 ] || [ "$code" -ne "$expected" ]; then
    mark=" **(expected exit $expected)**"
    status=1
  fi
  echo "| $n | $label | $code$mark | ${message:0:300} |"
}
case_() {
  local expected=$1 label=$2
  shift 2
  n=$((n + 1))
  rm -rf "out$n"
  local out=(--out "out$n")
  [[ " $* " == *" --out "* ]] && out=()
  row "$expected" "$label" "$exe" run "$@" "${out[@]}"
}
# cmd EXPECTED LABEL ARGS...: any other command, `clusterlab ARGS`.
cmd() {
  local expected=$1 label=$2
  shift 2
  n=$((n + 1))
  row "$expected" "$label" "$exe" "$@"
}
g() { case_ 1 "$1" --scene "$2" --method morton "${small[@]}"; }
g "missing scene file" missing.glb
g "a directory as --scene" a_directory.glb
g "a FIFO as --scene (must not block)" fifo.glb
g "a character device as --scene" /dev/null
g "an empty file" empty.gltf
g "not JSON" not_json.gltf
g "truncated JSON" truncated.gltf
g "JSON nested 300 deep (extras)" deep_json.gltf
g "GLB version 1" glb_v1.glb
g "GLB shorter than its header" glb_short.glb
g "GLB declaring more bytes than it has" glb_long.glb
g "GLB whose first chunk is BIN" glb_not_json.glb
g "unknown extensionsRequired" ext_required.gltf
g "default scene out of range" scene_range.gltf
g "scene -1" scene_minus_one.gltf
g "mesh -1 (tinygltf: absent)" mesh_minus_one.gltf
g "mesh 2^32 (tinygltf: wraps to 0)" mesh_2_32.gltf
g "mesh 0.5" mesh_fraction.gltf
g "mesh \"0\" (a string)" mesh_string.gltf
g "negative bufferView byteOffset (tinygltf: 0)" view_offset_negative.gltf
g "accessor count 2^62 (wrapped the bounds check)" count_huge.gltf
g "accessor past its buffer view" count_past_view.gltf
g "buffer view past its buffer" view_past_buffer.gltf
g "4 indices for TRIANGLES" index_count_4.gltf
g "byteStride 4 for 12-byte positions" stride_small.gltf
g "byteStride 256" stride_large.gltf
g "u16 positions" positions_u16.gltf
g "sparse accessor" sparse.gltf
g "Draco-compressed primitive" draco.gltf
g "points only (no triangles)" points_only.gltf
g "root node listed twice" root_twice.gltf
g "node with two parents (the same child twice)" two_parents.gltf
g "node cycle" cycle.gltf
g "child index out of range" child_range.gltf
g "glTF camera at 1e30 (every camera of the file is used)" camera_far.gltf
g "scene scaled to 1e30" far_scale.gltf
g "scale 1e39 (positions overflow float)" huge_scale.gltf
g "zero extent (scale 0)" flat_point.gltf
g "buffer URI outside the folder (../quad.bin exists)" sub/uri_outside.gltf
g "buffer URI missing" uri_missing.gltf
g "buffer URI a directory" uri_directory.gltf
g "buffer URI a FIFO (must not block)" uri_fifo.gltf
g "bad base64 in a data: URI" uri_bad_base64.gltf
case_ 0 "an unreferenced vertex at 1.7e38 (accepted: bounds are referenced vertices)" \
  --scene far_unreferenced.gltf --method morton "${small[@]}"
case_ 0 "GLB named in upper case (accepted: magic bytes)" --scene GOOD.GLB --method morton "${small[@]}"
c() { case_ 1 "$1" --scene good.glb --clusters "$2" "${small[@]}"; }
c "missing .clu" missing.clu
c ".clu without CLU1 header" clu_no_header.clu
c ".clu shorter than its header says" clu_short.clu
c ".clu with a triangle twice" clu_duplicate.clu
c ".clu with an empty cluster" clu_empty_cluster.clu
c ".clu with a triangle id out of range" clu_out_of_range.clu
c ".clu with 3 items for 2 triangles" clu_three_items.clu
c "a directory as --clusters" clu_directory.clu
case_ 0 "a good .clu (accepted)" --scene good.glb --clusters good.clu "${small[@]}"
case_ 0 "--clusters beside --method (accepted: two methods)" --scene good.glb --clusters mine=good.clu --method morton \
  "${small[@]}"
case_ 1 "--clusters named after a method" --scene good.glb --clusters clusterlib=good.clu "${small[@]}"
case_ 1 "--clusters with one name twice" --scene good.glb --clusters a=good.clu --clusters a=good.clu "${small[@]}"
case_ 1 "--clusters NAME=FILE whose NAME has a space (read as a file name)" --scene good.glb --clusters "my clu=good.clu" "${small[@]}"
# o EXPECTED LABEL OPTIONS...: a small built-in run with OPTIONS, which replace the small defaults.
o() {
  local expected=$1 label=$2 args=(--triangles 2000 --method morton "${small[@]}") kept=() k
  shift 2
  for ((k = 0; k < ${#args[@]}; k++)); do
    if [[ ${args[k]} == --* && " $* " == *" ${args[k]} "* ]]; then
      [[ ${args[k + 1]:-} == --* ]] || k=$((k + 1))  # the replaced option's value
    else
      kept+=("${args[k]}")
    fi
  done
  case_ "$expected" "$label" "${kept[@]}" "$@"
}
o 1 "--width 0" --width 0
o 1 "--height 100000" --height 100000
o 2 "--ao-samples -1 (not an unsigned integer)" --ao-samples -1
o 1 "--ao-distance nan" --ao-distance nan
o 1 "--ao-distance inf" --ao-distance inf
o 1 "--underfill nan" --underfill nan
o 1 "--overlap -1" --overlap -1
o 1 "--underfill-vertices 1e30" --underfill-vertices 1e30
o 1 "--max-size 0" --max-size 0
o 1 "--min-size 200 above --max-size 128" --min-size 200 --max-size 128
o 1 "--triangles 0" --triangles 0
o 1 "--triangles 1000000000" --triangles 1000000000
o 2 "--triangles 1e12 (not an integer)" --triangles 1e12
o 1 "--views 9" --views 9
o 1 "--threads 100000" --threads 100000
o 1 "--method bogus" --method bogus
o 1 "--method morton,morton" --method morton,morton
o 1 "--method meshopt --max-size 3" --method meshopt --min-size 1 --max-size 3
o 1 "--adjacency bogus" --adjacency bogus
case_ 1 "--scene bogus (no such built-in or file)" --scene bogus "${small[@]}"
o 1 "--width 16384 --height 16384 (memory estimate)" --width 16384 --height 16384 --ao-samples 1024
o 2 "--no-such-option" --no-such-option
o 1 "--export-clusters is a file" --export-clusters a_file
case_ 1 "--out is a file" --triangles 2000 --method morton "${small[@]}" --out a_file
case_ 1 "--out a non-empty folder, not a results folder" --triangles 2000 --method morton "${small[@]}" --out not_results
case_ 0 "--triangles with a glTF scene (a warning)" --scene good.glb --triangles 5 --method morton "${small[@]}"

# --- the files clusterlab reads back: sweeps, merges, compare, replay, tune --
# A small sweep (4 points), a run, and damaged copies of them.
sweep_args=(--scene terrain --triangles 2000 --method morton,index --max-size 64,128 "${small[@]}")
"$exe" sweep "${sweep_args[@]}" --out sw > /dev/null 2>&1 || { echo "hostile_inputs.sh: the small sweep failed" >&2; exit 2; }
"$exe" run --triangles 2000 --method morton "${small[@]}" --out r1 > /dev/null 2>&1 || exit 2
copy() { rm -rf "$1"; cp -r "${2:-sw}" "$1"; }
# edit FILE PYTHON: FILE's JSON `d` changed by a Python statement.
edit() { /usr/bin/python3 -c "import json,sys; d=json.load(open('$1')); $2; json.dump(d, open('$1', 'w'))"; }
copy sw_deep && /usr/bin/python3 -c "
import json; l = open('sw_deep/points.jsonl').read().splitlines(); r = json.loads(l[0])
l[0] = json.dumps(r).replace('\"config\": {', '\"config\": {\"x\": ' + '[' * 200000 + ']' * 200000 + ', ', 1)
open('sw_deep/points.jsonl', 'w').write('\n'.join(l) + '\n')"
copy sw_fifo && rm sw_fifo/points.jsonl && mkfifo sw_fifo/points.jsonl
copy sw_fifo_json && rm sw_fifo_json/sweep.json && mkfifo sw_fifo_json/sweep.json
copy sw_zero && rm sw_zero/points.jsonl && ln -s /dev/zero sw_zero/points.jsonl
copy sw_zero_json && rm sw_zero_json/sweep.json && ln -s /dev/zero sw_zero_json/sweep.json
copy sw_dir_json && rm sw_dir_json/sweep.json && mkdir sw_dir_json/sweep.json
copy sw_loop && rm sw_loop/points.jsonl && ln -s points.jsonl sw_loop/points.jsonl
copy sw_kind && edit sw_kind/sweep.json "d['kind'] = 5"
copy sw_string && edit sw_string/sweep.json "d['grid']['max_size'] = ['64']"
copy sw_negative && edit sw_negative/sweep.json "d['grid']['max_size'] = [-1]"
copy sw_huge && edit sw_huge/sweep.json "d['grid']['cost_underfill'] = list(range(10000)); d['grid']['cost_overlap'] = list(range(10000))"
copy sw_no_env && edit sw_no_env/sweep.json "del d['environment']"
mkdir -p sw_tmp_only && echo '{' > sw_tmp_only/.sweep.json.tmp
copy r1_fifo r1 && rm r1_fifo/run.json && mkfifo r1_fifo/run.json
mkfifo replay_fifo.json
copy r1_tool r1 && edit r1_tool/run.json "d['tool'] = 7"
copy r1_width r1 && edit r1_width/run.json "d['settings']['width'] = 1e30"
copy r1_threads r1 && edit r1_threads/run.json "d['environment']['threads'] = 1e30"
copy r1_max_size r1 && edit r1_max_size/run.json "[m['config'].update(max_size=-1) for m in d['methods']]"
copy r1_budget r1 && edit r1_budget/run.json "d['scene']['triangle_budget'] = 2**32 + 2"
copy r1_missing sw && /usr/bin/python3 -c "
l = open('r1_missing/points.jsonl').read().splitlines(); open('r1_missing/points.jsonl', 'w').write('\n'.join(l[1:]) + '\n')"
copy r1_negative r1 && edit r1_negative/run.json "d['methods'][0]['sa_ratio'] = -0.5"
copy r1_fraction r1 && edit r1_fraction/run.json "d['methods'][0]['hit_agreement'] = 2"
copy r1_null r1 && edit r1_null/run.json "d['methods'][0]['fill'] = None"
copy r1_schema r1 && edit r1_schema/run.json "d['schema_version'] = 7"
copy r1_json r1 && ln -s "$work/r1/run.json" r1_json/compare.json
mkfifo compare_fifo.json
cp good.glb terrain.glb && mkdir -p elsewhere && cp good.glb elsewhere/good.glb
tune_small=(--budget 2 --triangles 2000 "${small[@]}" --threads 1)
cmd 1 "merge: a points.jsonl record nested 200,000 levels deep" merge sw_deep --out m1
cmd 1 "sweep --resume: the same" sweep "${sweep_args[@]}" --out sw_deep --resume
cmd 2 "compare: the same" compare sw sw_deep
cmd 1 "merge: a FIFO as points.jsonl" merge sw_fifo --out m2
cmd 1 "sweep --resume: a FIFO as points.jsonl" sweep "${sweep_args[@]}" --out sw_fifo --resume
cmd 2 "compare: a FIFO as points.jsonl in NEW" compare sw sw_fifo
cmd 1 "merge: a FIFO as sweep.json" merge sw_fifo_json --out m3
cmd 1 "sweep --resume: a FIFO as sweep.json" sweep "${sweep_args[@]}" --out sw_fifo_json --resume
cmd 1 "merge: /dev/zero as points.jsonl" merge sw_zero --out m4
cmd 1 "sweep --resume: /dev/zero as sweep.json" sweep "${sweep_args[@]}" --out sw_zero_json --resume
cmd 1 "merge: a folder as sweep.json" merge sw_dir_json --out m5
cmd 2 "compare: points.jsonl a symlink to itself" compare sw sw_loop
cmd 1 "merge: a number as sweep.json's kind" merge sw_kind --out m6
cmd 1 "merge: a text in a grid list" merge sw_string --out m7
cmd 1 "merge: -1 in the max_size list" merge sw_negative --out m8
cmd 1 "merge: a 16 KB sweep.json of 10^8 points" merge sw_huge --out m9
cmd 1 "merge: a shard without environment" merge sw_no_env --out m10
cmd 1 "sweep: 1000 x 1000 knob values" sweep --scene terrain --triangles 2000 --method morton --underfill "$(seq -s, 0 999)" --overlap "$(seq -s, 0 999)" "${small[@]}" --out sw_big
cmd 2 "sweep: --max-points -1" sweep "${sweep_args[@]}" --max-points -1 --out sw_neg
cmd 2 "sweep: --max-points 2^64 (CLI11: wraps to 0)" sweep "${sweep_args[@]}" --max-points 18446744073709551616 --out sw_wrap
cmd 1 "run: --pin 0,1023 (the kernel: drops 1023 in silence)" run --triangles 2000 --method morton "${small[@]}" --pin 0,1023 --out r_pin
cmd 1 "calibrate: one folder twice, by two spellings" calibrate sw ./sw/
copy sw_copy
cmd 1 "calibrate: a copy of a folder beside it" calibrate sw sw_copy
copy sw_cut && printf '{"schema_version": 1, "scene": "t' >> sw_cut/points.jsonl
cmd 1 "calibrate: a damaged last line" calibrate sw_cut
cmd 0 "sweep --resume: only .sweep.json.tmp left (a kill before the first rename)" sweep --scene terrain --triangles 2000 --method morton "${small[@]}" --out sw_tmp_only --resume
cmd 1 "run: a FIFO as run.json in --out" run --triangles 2000 --method morton "${small[@]}" --out r1_fifo
cmd 1 "tune: a FIFO as run.json in --out" tune --scene terrain "${tune_small[@]}" --out r1_fifo
cmd 1 "run --replay: a FIFO" run --replay replay_fifo.json --out rp1
cmd 1 "run --replay: /dev/zero" run --replay /dev/zero --out rp2
cmd 1 "run --replay: a number as tool" run --replay r1_tool/run.json --out rp3
cmd 1 "run --replay: width 1e30" run --replay r1_width/run.json --out rp4
cmd 1 "run --replay: threads 1e30" run --replay r1_threads/run.json --out rp5
cmd 1 "run --replay: max_size -1" run --replay r1_max_size/run.json --out rp6
cmd 1 "run --replay: triangle budget 2^32 + 2" run --replay r1_budget/run.json --out rp7
cmd 1 "compare: a point of BASE missing in NEW" compare sw r1_missing
cmd 0 "compare --allow-missing: the same" compare sw r1_missing --allow-missing
cmd 2 "compare: a negative sa_ratio in NEW" compare r1 r1_negative
cmd 2 "compare: hit_agreement 2 in NEW" compare r1 r1_fraction
cmd 2 "compare: fill null in BASE" compare r1_null r1
cmd 2 "compare: schema version 7" compare r1 r1_schema
cmd 0 "compare --json: a symlink to another run's run.json (replaced, not followed)" compare r1 r1 --json r1_json/compare.json
cmd 0 "compare --json: a FIFO (replaced, not opened)" compare r1 r1 --json compare_fifo.json
cmd 2 "tune: --budget -1" tune --scene terrain "${tune_small[@]}" --budget -1 --out t1
cmd 1 "tune: ./good.glb and good.glb" tune --scene ./good.glb,good.glb "${tune_small[@]}" --out t2
cmd 1 "tune: good.glb and elsewhere/good.glb" tune --scene good.glb,elsewhere/good.glb "${tune_small[@]}" --out t3
cmd 1 "tune: the built-in terrain and terrain.glb" tune --scene terrain,terrain.glb "${tune_small[@]}" --out t4
ln -sfn loop.glb loop.glb
cmd 1 "run: --scene a symlink to itself" run --scene loop.glb --method morton "${small[@]}" --out lp1
cmd 1 "run: --clusters a symlink to itself" run --scene good.glb --clusters a=loop.glb "${small[@]}" --out lp2
mkdir -p beside && mkdir -p beside/.old.tmp-AbC123
cmd 0 "run: a temporary folder a killed run left beside --out (reported)" run --triangles 2000 --method morton "${small[@]}" --out beside/run
cmd 1 "sweep: ./good.glb and good.glb" sweep --scene ./good.glb,good.glb --method morton "${small[@]}" --out sw_twice
# --- scripts/plot_sweep.py on damaged sweep folders (with matplotlib) --------
plot=$root/scripts/plot_sweep.py
if /usr/bin/python3 -c 'import matplotlib' 2> /dev/null; then
  # p EXPECTED LABEL FOLDER: the script on FOLDER, its row.
  p() { n=$((n + 1)); row "$1" "plot_sweep.py: $2" /usr/bin/python3 "$plot" "$3" --quiet; }
  copy pl_utf8 && printf '{"scene": "\xff"}\n' >> pl_utf8/points.jsonl
  copy pl_deep && /usr/bin/python3 -c "open('pl_deep/points.jsonl', 'a').write('[' * 200000 + ']' * 200000 + '\n')"
  copy pl_digits && /usr/bin/python3 -c "
import json; r = json.loads(open('pl_digits/points.jsonl').readline())
open('pl_digits/points.jsonl', 'a').write(json.dumps(r).replace('\"fill\": ', '\"fill\": ' + '9' * 5000 + ', \"x\": ', 1) + '\n')"
  copy pl_list && /usr/bin/python3 -c "
import json; l = [json.loads(x) for x in open('pl_list/points.jsonl')]; l[0]['config']['cost_overlap'] = [0.1]
open('pl_list/points.jsonl', 'w').write(''.join(json.dumps(x) + '\n' for x in l))"
  copy pl_no_config && /usr/bin/python3 -c "
import json; l = [json.loads(x) for x in open('pl_no_config/points.jsonl')]; del l[1]['config']
open('pl_no_config/points.jsonl', 'w').write(''.join(json.dumps(x) + '\n' for x in l))"
  copy pl_fifo && rm -f pl_fifo/metrics.json && mkfifo pl_fifo/metrics.json
  copy pl_plots_fifo && mkfifo pl_plots_fifo/plots.json
  p 2 "a points.jsonl line that is not UTF-8" pl_utf8
  p 2 "a points.jsonl line nested 200,000 levels deep" pl_deep
  p 2 "a 5,000-digit integer" pl_digits
  p 2 "a list as a knob value" pl_list
  p 2 "a point without config" pl_no_config
  p 2 "a FIFO as metrics.json" pl_fifo
  p 4 "a FIFO as plots.json (an output it cannot write)" pl_plots_fifo
fi
exit $status
