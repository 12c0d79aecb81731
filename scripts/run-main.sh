#!/usr/bin/env bash
# Everything a fresh Debian 12 machine needs to run the main job: dependencies,
# the release build, then `clusterlab run` on the default built-in scene (a
# 1M-triangle terrain, 1024x768, 8 AO rays per hit, methods clusterlib, morton
# and index against flat). Extra arguments go to `clusterlab run` (see
# build/release/harness/clusterlab run --help).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh release
exec build/release/harness/clusterlab run "$@"
