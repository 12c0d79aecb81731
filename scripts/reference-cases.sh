# The reference points of the regression gate, in one place: sourced by
# scripts/make-reference.sh (which writes results/reference/) and by
# scripts/gate.sh (which runs them fresh and compares). Run from the root.

# Small enough that all cases take well under a minute on 2 cores; the
# deterministic figures do not depend on --threads (results/README.md).
REFERENCE_FLAGS=(--triangles 20000 --width 96 --height 72 --views 2 --ao-samples 2 --repeat 1)
REFERENCE_METHODS=clusterlib,morton,meshopt
REFERENCE_THREADS=2
REFERENCE_BUILTIN=(terrain city foliage spheres)
REFERENCE_SHARED_DIR=${CLUSTERLAB_SHARED_SCENES:-../shared/scenes}  # a fork may have none

# Prints "NAME SCENE" per case: the built-in scenes, then each shared scene
# present (a fork without ../shared has only the built-in ones).
reference_cases() {
  local name file
  for name in "${REFERENCE_BUILTIN[@]}"; do echo "$name $name"; done
  for file in "$REFERENCE_SHARED_DIR"/*.glb; do
    [ -e "$file" ] && echo "$(basename "$file" .glb) $file"
  done
  return 0
}

# run_reference_cases CLUSTERLAB OUT [THREADS] [images]: every case into
# OUT/NAME; images (the gate's comparison sheets for CI) only when asked,
# since the committed reference keeps run.json and summary.txt alone.
run_reference_cases() {
  local clusterlab=$1 out=$2 threads=${3:-$REFERENCE_THREADS} name scene images=(--no-images)
  [ "${4:-}" = images ] && images=()
  while read -r name scene; do
    "$clusterlab" run --scene "$scene" "${REFERENCE_FLAGS[@]}" --method "$REFERENCE_METHODS" --threads "$threads" \
      "${images[@]}" --out "$out/$name" > /dev/null
  done < <(reference_cases)
}
