#!/usr/bin/python3
"""Pictures of a sweep or a tune folder, made from its points.jsonl alone.

    /usr/bin/python3 scripts/plot_sweep.py FOLDER [--metric NAME]

Each line of FOLDER/points.jsonl is one point (harness/src/report/run_report.hpp,
pointJson): a run.json `methods` entry plus "scene". Per scene and method the
script finds which config keys vary across the points and draws, into FOLDER:
  heatmap-*.png  two varying knobs: the metric over the grid, the value in
                 each cell, the best cell framed (more than two knobs: one
                 heatmap per pair, the others held at the best point's values)
  line-*.png     one varying knob: the metric along it, the baselines at the
                 same sizes as horizontal lines
  pareto-*.png   per scene: cluster count against the metric, every point,
                 the Pareto front highlighted, the baselines, the default
                 config and the best point marked
  scatter-*.png  per scene with timed points: each ray-cost count against
                 the median two-level/flat time ratio, a min-max bar per
                 point, one colour per method (what the sweep's correlation
                 table measures, pictured)
and plots.json, which lists every picture and, for a heatmap, its grid, so
that tests can check each point's cell. Exit codes: 0 done, 2 unusable input,
3 matplotlib missing (Debian's python3-matplotlib; use /usr/bin/python3).
"""

import argparse
import json
import math
import os
import re
import sys
import textwrap

DEFAULT_METRIC = "visits_per_ao_ray"

# What each metric of a run.json `methods` entry is: its label, its unit and
# which way is better ("min", "max" or None when neither is), from the metric
# catalogue clusterlab writes into every sweep and tune folder (metrics.json;
# harness/src/base/metric_catalogue.hpp). Filled by read_catalogue.
METRICS = {}

# Methods drawn as reference marks and lines in the other methods' pictures.
BASELINES = ("index", "morton", "random", "meshopt")

# The default config's knobs (nvcluster_defaultConfig with the harness's sizes,
# harness/src/cluster/knobs.hpp), to mark the default in a sweep's Pareto
# plot; a tune folder names its own default in tune.json.
DEFAULT_CONFIG = {"min_size": 32, "max_size": 128, "cost_underfill": 0.1, "cost_overlap": 0.1,
                  "cost_underfill_vertices": 0.0, "max_vertices": 0, "presplit_threshold": 0, "adjacency": "none"}

# The deterministic counts the scatter plots set against the time, per ray kind.
SCATTER_METRICS = ("cost_ratio_{kind}", "pierced_per_{kind}_ray", "visits_per_{kind}_ray")

# Knobs in the order rows, then columns, take them.
KNOB_ORDER = ("cost_underfill", "cost_overlap", "min_size", "max_size", "presplit_threshold", "max_vertices",
              "cost_underfill_vertices", "adjacency")


class InputError(Exception):
    """Unusable input: one line for the user."""


def read_points(folder):
    path = os.path.join(folder, "points.jsonl")
    if not os.path.isdir(folder):
        raise InputError(f"{folder}: no such folder")
    if not os.path.isfile(path):
        raise InputError(f"{folder}: no points.jsonl")
    points = []
    with open(path, encoding="utf-8") as lines:
        for number, line in enumerate(lines, 1):
            if not line.strip():
                continue
            try:
                point = json.loads(line)
            except json.JSONDecodeError as error:
                raise InputError(f"{path}:{number}: not JSON ({error.msg})") from None
            if not isinstance(point, dict) or not isinstance(point.get("scene"), str) or not isinstance(
                    point.get("method"), str) or not isinstance(point.get("config", {}), dict):
                raise InputError(f"{path}:{number}: a point needs \"scene\", \"method\" and a \"config\" object")
            points.append(point)
    if not points:
        raise InputError(f"{path}: no points")
    return points


def read_catalogue(path):
    """METRICS from clusterlab's metrics.json at `path`."""
    hint = f"`clusterlab metrics --json > {path}` writes one"
    try:
        with open(path, encoding="utf-8") as file:
            catalogue = json.load(file)
    except OSError:
        raise InputError(f"{path}: no metric catalogue ({hint})") from None
    except ValueError:
        raise InputError(f"{path}: not JSON ({hint})") from None
    entries = catalogue.get("metrics") if isinstance(catalogue, dict) else None
    if not isinstance(entries, list) or not all(isinstance(m, dict) and isinstance(m.get("name"), str)
                                                for m in entries):
        raise InputError(f"{path}: not a clusterlab metric catalogue ({hint})")
    directions = {"lower": "min", "higher": "max"}
    return {m["name"]: (str(m.get("label", m["name"])), str(m.get("unit", "")), directions.get(m.get("better")))
            for m in entries}


def folder_metric(folder):
    """The "metric" that sweep.json or tune.json names, if any."""
    for name in ("sweep.json", "tune.json"):
        try:
            with open(os.path.join(folder, name), encoding="utf-8") as file:
                metric = json.load(file).get("metric")
        except (OSError, ValueError, AttributeError):
            continue
        if isinstance(metric, str):
            return metric
    return None


def folder_default(folder):
    """The default config: tune.json's, else DEFAULT_CONFIG."""
    try:
        with open(os.path.join(folder, "tune.json"), encoding="utf-8") as file:
            config = json.load(file)["default"]["config"]
        if isinstance(config, dict):
            return config
    except (OSError, ValueError, KeyError, TypeError):
        pass
    return DEFAULT_CONFIG


def same_config(a, b):
    """Whether config a has b's value for each of its knobs, float knobs to
    float32 precision (points.jsonl holds 0.1f as 0.10000000149011612)."""
    for key, value in a.items():
        if key not in b:
            return False
        other = b[key]
        if isinstance(value, (int, float)) and isinstance(other, (int, float)):
            if not math.isclose(value, other, rel_tol=1e-6, abs_tol=1e-9):
                return False
        elif value != other:
            return False
    return True


def metric_value(point, metric):
    value = point
    for part in metric.split("."):
        if not isinstance(value, dict):
            return None
        value = value.get(part)
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        return None
    return float(value)


def describe(metric):
    label, unit, direction = METRICS.get(metric, (metric, "", None))
    return label, unit, direction


def better(a, b, direction):
    """Whether value a beats b (ties: the earlier point stays best)."""
    return a > b if direction == "max" else a < b


def knob_key(knob):
    return (KNOB_ORDER.index(knob) if knob in KNOB_ORDER else len(KNOB_ORDER), knob)


def sort_values(values):
    if all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in values):
        return sorted(values)
    return sorted(values, key=str)


def determines(points, a, b):
    """Whether knob a's value fixes knob b's across the points."""
    seen = {}
    for p in points:
        key, value = json.dumps(p["config"].get(a)), json.dumps(p["config"].get(b))
        if seen.setdefault(key, value) != value:
            return False
    return True


def varying_knobs(points):
    """The config keys with more than one value, in KNOB_ORDER; of two that
    move together (tune --tune-sizes keeps min_size a fixed fraction of
    max_size) only the later one, which would otherwise give heatmaps of a
    diagonal."""
    knobs = sorted({k for p in points for k in p["config"]}, key=knob_key)
    knobs = [k for k in knobs if len({json.dumps(p["config"].get(k)) for p in points}) > 1]
    return [k for i, k in enumerate(knobs)
            if not any(determines(points, k, j) and determines(points, j, k) for j in knobs[i + 1:])]


def best_point(points, metric, direction):
    best = None
    for point in points:
        value = metric_value(point, metric)
        if value is not None and (best is None or better(value, metric_value(best, metric), direction or "min")):
            best = point
    return best


def slug(text):
    return re.sub(r"[^A-Za-z0-9_.-]+", "_", str(text)).strip("_") or "x"


def title(scene, method, metric):
    label, unit, _ = describe(metric)
    return f"{scene}, {method}: {label}\n{metric}" + (f" in {unit}" if unit else "")


def axis_label(metric, width=44):
    """The metric's label and unit, wrapped so that it fits beside a plot."""
    label, unit, _ = describe(metric)
    return textwrap.fill(f"{label} [{unit}]" if unit else label, width)


def format_value(value):
    return f"{value:.4g}"


def format_knob(value):
    """A knob value as the user typed it: points.jsonl holds float knobs as
    doubles (0.1f is 0.10000000149011612)."""
    return f"{value:.6g}" if isinstance(value, float) else str(value)


def format_config(config):
    return ", ".join(f"{k} {format_knob(v)}" for k, v in sorted(config.items()))


def baseline_values(points, scene, fixed, metric):
    """Baseline points of `scene` whose sizes agree with `fixed` (all of them
    when none agrees), as (label, value)."""
    lines = []
    for method in BASELINES:
        candidates = [p for p in points if p["scene"] == scene and p["method"] == method and
                      metric_value(p, metric) is not None]
        matching = [p for p in candidates if all(fixed.get(k, v) == v for k, v in p["config"].items())]
        for p in matching or candidates:
            sizes = format_config(p["config"])
            lines.append({"method": method, "config": p["config"], "value": metric_value(p, metric),
                          "label": f"{method} ({sizes})" if sizes else method})
    return lines


def draw_heatmap(plt, folder, scene, method, points, row_knob, column_knob, metric, fixed):
    _, _, direction = describe(metric)
    rows = sort_values(list({p["config"][row_knob] for p in points}))
    columns = sort_values(list({p["config"][column_knob] for p in points}))
    cells = [[None for _ in columns] for _ in rows]
    for point in points:
        value = metric_value(point, metric)
        r, c = rows.index(point["config"][row_knob]), columns.index(point["config"][column_knob])
        if value is not None and (cells[r][c] is None or better(value, cells[r][c], direction or "min")):
            cells[r][c] = value
    best = None
    for r, row in enumerate(cells):
        for c, value in enumerate(row):
            if value is not None and (best is None or better(value, best["value"], direction or "min")):
                best = {"row": r, "column": c, "value": value}
    if best is None:
        return None

    import numpy
    grid = numpy.ma.masked_invalid(numpy.array([[math.nan if v is None else v for v in row] for row in cells]))
    figure, axes = plt.subplots(figsize=(max(6.4, 1.6 + 0.8 * len(columns)), max(4.8, 1.8 + 0.5 * len(rows))))
    colours = plt.get_cmap("viridis_r" if direction == "max" else "viridis").copy()
    colours.set_bad("#dddddd")
    image = axes.imshow(grid, cmap=colours, origin="lower", aspect="auto")
    figure.colorbar(image, ax=axes, label=f"{metric} [{describe(metric)[1]}]")
    low, high = float(grid.min()), float(grid.max())
    for r, row in enumerate(cells):
        for c, value in enumerate(row):
            if value is None:
                continue
            dark = high > low and (value - low) / (high - low) < 0.5
            axes.text(c, r, format_value(value), ha="center", va="center", fontsize=7,
                      color="white" if dark != (direction == "max") else "black")
    axes.add_patch(plt.Rectangle((best["column"] - 0.5, best["row"] - 0.5), 1, 1, fill=False, edgecolor="red",
                                 linewidth=2.5))
    axes.set_xticks(range(len(columns)), [format_knob(v) for v in columns], rotation=45 if len(columns) > 6 else 0)
    axes.set_yticks(range(len(rows)), [format_knob(v) for v in rows])
    axes.set_xlabel(column_knob)
    axes.set_ylabel(row_knob)
    held = format_config(fixed)
    axes.set_title(title(scene, method, metric) + f"\nbest (red) {format_value(best['value'])} at {row_knob} "
                   f"{format_knob(rows[best['row']])}, {column_knob} {format_knob(columns[best['column']])}" +
                   (f"; {held}" if held else ""),
                   fontsize=9)
    name = f"heatmap-{slug(scene)}-{slug(method)}-{slug(row_knob)}-{slug(column_knob)}-{slug(metric)}.png"
    figure.tight_layout()
    figure.savefig(os.path.join(folder, name), dpi=90)
    plt.close(figure)
    return {"kind": "heatmap", "file": name, "scene": scene, "method": method, "metric": metric,
            "row_knob": row_knob, "column_knob": column_knob, "rows": rows, "columns": columns, "cells": cells,
            "best": best, "fixed": fixed}


def draw_line(plt, folder, scene, method, points, knob, metric, fixed, all_points):
    _, _, direction = describe(metric)
    pairs = [(p["config"][knob], metric_value(p, metric)) for p in points]
    pairs = [(x, y) for x, y in pairs if y is not None]
    if not pairs:
        return None
    xs = sort_values(list({x for x, _ in pairs}))
    ys = [min(y for x, y in pairs if x == value) if direction != "max" else max(y for x, y in pairs if x == value)
          for value in xs]
    numeric = all(isinstance(x, (int, float)) for x in xs)
    positions = xs if numeric else list(range(len(xs)))
    best = 0
    for i, y in enumerate(ys):
        if better(y, ys[best], direction or "min"):
            best = i
    figure, axes = plt.subplots(figsize=(6.4, 4.2))
    axes.plot(positions, ys, "o-", color="tab:blue", label=method)
    axes.plot([positions[best]], [ys[best]], "*", color="red", markersize=14, label=f"best {format_value(ys[best])}")
    baselines = baseline_values(all_points, scene, fixed, metric) if method not in BASELINES else []
    styles = ("--", ":", "-.", (0, (5, 1)))
    # A baseline more than 4 times off the curve (index on a scanned mesh:
    # hundreds of boxes per ray) would flatten it: the legend names it.
    low, high = min(ys), max(ys)
    for i, line in enumerate(baselines):
        text = f"{line['label']} {format_value(line['value'])}"
        if low <= 0 or low / 4 <= line["value"] <= high * 4:
            axes.axhline(line["value"], linestyle=styles[i % len(styles)], color=f"C{(i + 1) % 10}", label=text)
        else:
            axes.plot([], [], " ", label=text + " (off the scale)")
    if not numeric:
        axes.set_xticks(positions, [format_knob(x) for x in xs])
    axes.set_xlabel(knob)
    axes.set_ylabel(axis_label(metric))
    axes.set_title(title(scene, method, metric), fontsize=9)
    axes.legend(fontsize=7)
    axes.grid(alpha=0.3)
    name = f"line-{slug(scene)}-{slug(method)}-{slug(knob)}-{slug(metric)}.png"
    figure.tight_layout()
    figure.savefig(os.path.join(folder, name), dpi=90)
    plt.close(figure)
    return {"kind": "line", "file": name, "scene": scene, "method": method, "metric": metric, "knob": knob,
            "x": xs, "y": ys, "best": {"index": best, "value": ys[best]}, "fixed": fixed,
            "baselines": [{k: line[k] for k in ("method", "config", "value")} for line in baselines]}


def pareto_front(pairs, direction):
    """Indices of the points no other point beats in both fewer clusters and
    a better metric, in order of cluster count."""
    sign = -1.0 if direction == "max" else 1.0
    order = sorted(range(len(pairs)), key=lambda i: (pairs[i][0], sign * pairs[i][1], i))
    front, best = [], math.inf
    for i in order:
        if sign * pairs[i][1] < best:
            front.append(i)
            best = sign * pairs[i][1]
    return front


def draw_pareto(plt, folder, scene, points, metric, default_config):
    _, _, direction = describe(metric)
    chosen = [p for p in points if metric_value(p, "cluster_count") is not None and metric_value(p, metric) is not None]
    if not chosen:
        return None
    pairs = [(metric_value(p, "cluster_count"), metric_value(p, metric)) for p in chosen]
    front = pareto_front(pairs, direction)
    figure, axes = plt.subplots(figsize=(6.4, 4.4))
    others = [i for i, p in enumerate(chosen) if p["method"] not in BASELINES]
    axes.scatter([pairs[i][0] for i in others], [pairs[i][1] for i in others], s=14, color="tab:gray",
                 label="points")
    axes.plot([pairs[i][0] for i in front], [pairs[i][1] for i in front], "o-", color="tab:red", markersize=5,
              label="Pareto front")
    markers = {"index": "s", "morton": "^", "random": "v", "meshopt": "D"}
    for method in BASELINES:
        mine = [i for i, p in enumerate(chosen) if p["method"] == method]
        if mine:
            axes.scatter([pairs[i][0] for i in mine], [pairs[i][1] for i in mine], marker=markers[method], s=50,
                         edgecolors="black", label=method, zorder=3)
    # The default config and the best clusterlib point, named on the plot.
    clustered = [i for i in others if chosen[i]["method"] == "clusterlib"]
    marked = {}
    for i in clustered:
        if same_config(chosen[i]["config"], default_config):
            marked["default"] = i
            break
    if clustered:
        best = clustered[0]
        for i in clustered:
            if better(pairs[i][1], pairs[best][1], direction or "min"):
                best = i
        marked["best"] = best
    for label, i in marked.items():
        axes.scatter([pairs[i][0]], [pairs[i][1]], s=90, facecolors="none", edgecolors="black", zorder=4)
        text = "default = best" if label == "default" and marked.get("best") == i else label
        if label == "best" and marked.get("default") == i:
            continue
        axes.annotate(text, (pairs[i][0], pairs[i][1]), xytext=(8, 8 if label == "best" else -14),
                      textcoords="offset points", fontsize=8,
                      arrowprops={"arrowstyle": "-", "color": "black", "lw": 0.6})
    values = [y for _, y in pairs]
    # A baseline far off (index on a scanned mesh: hundreds of boxes per ray)
    # would flatten every other point onto one line.
    logarithmic = min(values) > 0 and max(values) > 20 * min(values)
    if logarithmic:
        axes.set_yscale("log")
    axes.set_xlabel("cluster count [clusters]")
    axes.set_ylabel(axis_label(metric))
    axes.set_title(title(scene, "every method", metric) + f"\n{len(chosen)} points, {len(front)} on the front" +
                   (", log scale" if logarithmic else ""), fontsize=9)
    axes.legend(fontsize=7)
    axes.grid(alpha=0.3)
    name = f"pareto-{slug(scene)}-{slug(metric)}.png"
    figure.tight_layout()
    figure.savefig(os.path.join(folder, name), dpi=90)
    plt.close(figure)
    return {"kind": "pareto", "file": name, "scene": scene, "metric": metric, "points": len(chosen),
            "log_scale": logarithmic,
            "marked": {label: {"config": chosen[i]["config"], "cluster_count": pairs[i][0], "value": pairs[i][1]}
                       for label, i in marked.items()},
            "front": [{"method": chosen[i]["method"], "config": chosen[i]["config"], "cluster_count": pairs[i][0],
                       "value": pairs[i][1]} for i in front]}


def time_ratio(point, kind):
    """The two-level/flat time ratio of a point (the inverse of its throughput
    ratio `KIND_ratio`) as (median, min, max), from its repeats when it has
    them; None when it was not timed."""
    spread = point.get("spread", {}).get(f"{kind}_ratio") if isinstance(point.get("spread"), dict) else None
    samples = spread.get("samples") if isinstance(spread, dict) else None
    if isinstance(samples, list) and samples and all(isinstance(v, (int, float)) and v > 0 for v in samples):
        times = sorted(1.0 / v for v in samples)
        middle = len(times) // 2
        median = times[middle] if len(times) % 2 else 0.5 * (times[middle - 1] + times[middle])
        return median, times[0], times[-1]
    ratio = metric_value(point, f"{kind}_ratio")
    return (1.0 / ratio, 1.0 / ratio, 1.0 / ratio) if ratio and ratio > 0 else None


def draw_scatter(plt, folder, scene, points):
    """Each ray-cost count against the median time ratio, primary and AO."""
    timed = [p for p in points if p["method"] != "flat" and
             (time_ratio(p, "primary") is not None or time_ratio(p, "ao") is not None)]
    panels = [(kind, template.format(kind=kind)) for kind in ("primary", "ao") for template in SCATTER_METRICS]
    panels = [(kind, metric) for kind, metric in panels if any(metric_value(p, metric) is not None for p in timed)]
    if not timed or not panels:
        return None
    columns = len(SCATTER_METRICS)
    rows = len({kind for kind, _ in panels})
    figure, grid = plt.subplots(rows, columns, figsize=(4.0 * columns, 3.4 * rows), squeeze=False)
    methods = sorted({p["method"] for p in timed}, key=lambda m: (m in BASELINES, m))
    colours = {m: f"C{i % 10}" for i, m in enumerate(methods)}
    drawn, used = [], set()
    for r, kind in enumerate(sorted({k for k, _ in panels}, key=("primary", "ao").index)):
        mine = [metric for k, metric in panels if k == kind]
        for c in range(columns):
            axes = grid[r][c]
            if c >= len(mine):
                axes.axis("off")
                continue
            metric = mine[c]
            values = []
            for method in methods:
                xs, ys, low, high = [], [], [], []
                for p in timed:
                    x, t = metric_value(p, metric), time_ratio(p, kind)
                    if p["method"] == method and x is not None and t is not None:
                        xs.append(x), ys.append(t[0]), low.append(t[0] - t[1]), high.append(t[2] - t[0])
                if xs:
                    axes.errorbar(xs, ys, yerr=[low, high], fmt="o", markersize=4, capsize=2, elinewidth=0.8,
                                  color=colours[method], label=method if method not in used else None)
                    used.add(method)
                    values += [{"method": method, "x": x, "median": y, "min": y - lo, "max": y + hi}
                               for x, y, lo, hi in zip(xs, ys, low, high)]
            xs = [v["x"] for v in values]
            if min(xs) > 0 and max(xs) > 20 * min(xs):
                axes.set_xscale("log")
            axes.set_xlabel(axis_label(metric, 48), fontsize=8)
            axes.set_ylabel(f"{'AO' if kind == 'ao' else kind} time two-level/flat\n(median, min-max)", fontsize=8)
            axes.tick_params(labelsize=7)
            axes.grid(alpha=0.3)
            drawn.append({"metric": metric, "ray": kind, "points": values})
    figure.suptitle(f"{scene}: deterministic counts against the measured time ratio "
                    f"(above 1: slower than flat)", fontsize=10)
    handles, labels = [], []
    for row in grid:
        for axes in row:
            h, l = axes.get_legend_handles_labels()
            handles += h
            labels += l
    figure.legend(handles, labels, loc="lower center", ncol=max(1, len(labels)), fontsize=8, frameon=False)
    figure.tight_layout(rect=(0, 0.06, 1, 0.95))
    name = f"scatter-{slug(scene)}.png"
    figure.savefig(os.path.join(folder, name), dpi=90)
    plt.close(figure)
    return {"kind": "scatter", "file": name, "scene": scene, "methods": methods, "panels": drawn}


def grid_pictures(plt, folder, scene, method, points, metric, all_points):
    """The heatmaps or the line plot of one scene and method."""
    knobs = varying_knobs(points)
    best = best_point(points, metric, describe(metric)[2])
    if best is None or not knobs:
        return []
    pictures = []
    if len(knobs) == 1:
        fixed = {k: v for k, v in best["config"].items() if k != knobs[0]}
        pictures.append(draw_line(plt, folder, scene, method, points, knobs[0], metric, fixed, all_points))
        return pictures
    for a in range(len(knobs)):
        for b in range(a + 1, len(knobs)):
            held = [k for k in knobs if k not in (knobs[a], knobs[b])]
            fixed = {k: best["config"].get(k) for k in held}
            sliced = [p for p in points if all(p["config"].get(k) == v for k, v in fixed.items())]
            pictures.append(draw_heatmap(plt, folder, scene, method, sliced, knobs[a], knobs[b], metric, fixed))
    return pictures


def main():
    parser = argparse.ArgumentParser(description="Pictures of a clusterlab sweep or tune folder (points.jsonl).")
    parser.add_argument("folder", help="a folder holding points.jsonl; the pictures and plots.json go there")
    parser.add_argument("--quiet", action="store_true", help="no line on success")
    parser.add_argument("--metric", help=f"a metric of points.jsonl (default: sweep.json's or tune.json's "
                                         f"\"metric\", else {DEFAULT_METRIC}); `clusterlab metrics` lists them")
    parser.add_argument("--metrics", help="the metric catalogue (default: FOLDER/metrics.json, which clusterlab "
                                          "writes; `clusterlab metrics --json` prints it)")
    arguments = parser.parse_args()
    try:
        points = read_points(arguments.folder)
        METRICS.update(read_catalogue(arguments.metrics or os.path.join(arguments.folder, "metrics.json")))
        metric = arguments.metric or folder_metric(arguments.folder) or DEFAULT_METRIC
        if not any(metric_value(p, metric) is not None for p in points):
            raise InputError(f"no point of {arguments.folder} has the metric '{metric}'")
    except InputError as error:
        print(f"plot_sweep: {error}", file=sys.stderr)
        return 2
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("plot_sweep: matplotlib is missing (Debian's python3-matplotlib, with /usr/bin/python3)",
              file=sys.stderr)
        return 3

    pictures = []
    scenes = sorted({p["scene"] for p in points})
    for scene in scenes:
        mine = [p for p in points if p["scene"] == scene]
        for method in sorted({p["method"] for p in mine}):
            pictures += grid_pictures(plt, arguments.folder, scene, method, [p for p in mine if p["method"] == method],
                                      metric, points)
        pictures.append(draw_pareto(plt, arguments.folder, scene, mine, metric, folder_default(arguments.folder)))
        pictures.append(draw_scatter(plt, arguments.folder, scene, mine))
    pictures = [p for p in pictures if p is not None]
    label, unit, direction = describe(metric)
    with open(os.path.join(arguments.folder, "plots.json"), "w", encoding="utf-8") as file:
        json.dump({"metric": metric, "label": label, "unit": unit, "better": direction, "plots": pictures}, file,
                  indent=1)
        file.write("\n")
    if not arguments.quiet:
        print(f"plot_sweep: {len(pictures)} pictures of {metric} in {arguments.folder}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
