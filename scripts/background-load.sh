#!/usr/bin/env bash
# The standard background load of the timing measurements (doc/run.md,
# "Timing estimators"): one process that keeps one core busy for SECONDS
# (default 600) and then stops by itself, in cycles of about 100 ms:
#   50 ms of compute: integer arithmetic in the interpreter (no memory
#         traffic beyond its own few cache lines);
#   50 ms of memory traffic: copies of a 64 MiB buffer into another (numpy),
#         which takes memory bandwidth and evicts the shared caches.
# So it does what "another job on the machine" does to a timed trace: it
# takes a core's time slices and the caches' contents.
#   scripts/background-load.sh [SECONDS]     runs in the foreground; & for the background
set -euo pipefail
seconds=${1:-600}
[[ $seconds =~ ^[0-9]+$ ]] && [ "$seconds" -ge 1 ] && [ "$seconds" -le 86400 ] \
  || { echo "usage: scripts/background-load.sh [SECONDS, 1 to 86400]" >&2; exit 2; }
exec timeout "$seconds" /usr/bin/python3 - <<'PY'
import time
import numpy as np
a = np.ones(64 << 17, dtype=np.float64)  # 64 MiB
b = np.empty_like(a)
x = 1
while True:
    end = time.monotonic() + 0.05
    while time.monotonic() < end:
        for _ in range(1000):
            x = (x * 1103515245 + 12345) & 0x7FFFFFFF
    end = time.monotonic() + 0.05
    while time.monotonic() < end:
        np.copyto(b, a)
PY
