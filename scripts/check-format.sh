#!/usr/bin/env bash
# Fails when a C or C++ file of the repository differs from what clang-format
# (Debian 12's clang-format 14, with .clang-format) would make of it.
# Fix with: git ls-files '*.c' '*.h' '*.cpp' '*.hpp' | xargs clang-format -i
set -euo pipefail
cd "$(dirname "$0")/.."
command -v clang-format >/dev/null || { echo "check-format: clang-format is not installed (scripts/install-deps.sh)" >&2; exit 1; }
git ls-files -z '*.c' '*.h' '*.cpp' '*.hpp' | xargs -0 clang-format --dry-run --Werror
echo "check-format: every file is formatted"
