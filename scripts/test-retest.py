#!/usr/bin/python3
"""Test-retest of the timing estimators: two identical sweeps, and for each
estimator (base/timing_estimators.hpp), per scene and method: the Spearman
correlation of its primary and AO ratios across the two, the median
relative difference of a point's two estimates (|a-b|), and the median
relative half-width of its interval (doc/run.md, "Timing estimators").

    scripts/test-retest.py SWEEP_A SWEEP_B

Each folder is a `clusterlab sweep` output (points.jsonl). Points are
matched by scene, method and config. Prints a table; exit 2 on misuse.
"""
import json
import sys

ESTIMATORS = ["wall_median", "cpu_median", "wall_min", "tile_min"]


def points(folder):
    out = {}
    with open(f"{folder}/points.jsonl", encoding="utf-8") as f:
        for line in f:
            p = json.loads(line)
            if "estimators" not in p:
                continue
            key = (p["scene"], p["method"], json.dumps(p["config"], sort_keys=True))
            out[key] = p
    return out


def ranks(values):
    order = sorted(range(len(values)), key=lambda i: values[i])
    r = [0.0] * len(values)
    i = 0
    while i < len(order):
        j = i
        while j + 1 < len(order) and values[order[j + 1]] == values[order[i]]:
            j += 1
        for k in range(i, j + 1):
            r[order[k]] = (i + j) / 2.0
        i = j + 1
    return r


def spearman(a, b):
    ra, rb = ranks(a), ranks(b)
    n = len(a)
    ma, mb = sum(ra) / n, sum(rb) / n
    cov = sum((x - ma) * (y - mb) for x, y in zip(ra, rb))
    va = sum((x - ma) ** 2 for x in ra) ** 0.5
    vb = sum((y - mb) ** 2 for y in rb) ** 0.5
    return cov / (va * vb) if va > 0 and vb > 0 else float("nan")


def median(v):
    s = sorted(v)
    n = len(s)
    return (s[(n - 1) // 2] + s[n // 2]) / 2 if n else float("nan")


def main(argv):
    if len(argv) != 3:
        print(__doc__.split("\n\n")[1], file=sys.stderr)
        return 2
    a, b = points(argv[1]), points(argv[2])
    common = sorted(set(a) & set(b))
    groups = {}
    for key in common:
        groups.setdefault(key[:2], []).append(key)
    print(f"{'scene':22} {'method':10} {'points':>6} {'estimator':11} | {'rho P':>6} {'rho AO':>6} | "
          f"{'|a-b| P':>8} {'|a-b| AO':>8} | {'half P':>7} {'half AO':>7}")
    for (scene, method), keys in sorted(groups.items()):
        if len(keys) < 4:
            continue
        for e in ESTIMATORS:
            rho, diff, half = [], [], []
            for kind in ("primary", "ao"):
                va = [a[k]["estimators"][kind][e]["ratio"] for k in keys]
                vb = [b[k]["estimators"][kind][e]["ratio"] for k in keys]
                rho.append(spearman(va, vb))
                # the retest error: how far the same point's two estimates are apart, relative
                diff.append(median([abs(x - y) / ((x + y) / 2) for x, y in zip(va, vb)]))
                half.append(median([(p["estimators"][kind][e]["high"] - p["estimators"][kind][e]["low"]) / 2
                                    / p["estimators"][kind][e]["ratio"]
                                    for p in [a[k] for k in keys] + [b[k] for k in keys]]))
            print(f"{scene:22} {method:10} {len(keys):6} {e:11} | {rho[0]:+6.2f} {rho[1]:+6.2f} | "
                  f"{diff[0]:8.2%} {diff[1]:8.2%} | {half[0]:7.2%} {half[1]:7.2%}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
