#!/usr/bin/env bash
# Everything a fresh Debian 12 machine needs to run the main job: dependencies,
# the release build, then clusterlab on the default built-in scene. Extra
# arguments go to clusterlab (try --help).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh release
exec build/release/harness/clusterlab "$@"
