#!/usr/bin/env bash
# Installs every build and test dependency of clusterlab from Debian 12's packages.
# Idempotent: when everything is already installed it prints nothing and exits 0.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git
  libtbb-dev            # parallel clustering and tracing
  libgtest-dev          # unit tests
  libbenchmark-dev      # bench/
  libembree-dev         # harness: ray tracing (Embree 3.13)
  libopenimageio-dev    # harness: images (found through pkg-config)
  fonts-dejavu-core     # harness: labels on images ("DejaVuSans")
  libglm-dev            # harness: vector maths
  libtinygltf-dev       # harness: glTF loading
  nlohmann-json3-dev    # harness: run.json
  libcli11-dev          # harness: command line
  libmeshoptimizer-dev  # harness: the meshopt baseline
  valgrind              # instruction-count benchmarks
  clang-format          # the format check of CI (scripts/check-format.sh)
  parallel              # tests: a sharded sweep through GNU parallel (harness/tests/sweep_shards.sh)
  jq                    # tests: sweep records compared field by field
  clang-14              # the libFuzzer targets (scripts/build.sh fuzz)
  libclang-rt-14-dev    # libFuzzer and the sanitizer runtimes for clang-14
  python3-matplotlib    # sweep and tune pictures (scripts/plot_sweep.py, with /usr/bin/python3)
  python3-dev           # the Python module (python/): headers of /usr/bin/python3
  python3-pybind11      # the Python module: bindings
  python3-numpy         # the Python module: arrays in and out
  python3-pandas        # the Python module: clusterlab.read() returns DataFrames
  python3-pytest        # tests of the Python module
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

sudo=""
[ "$(id -u)" -ne 0 ] && sudo="sudo"
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
