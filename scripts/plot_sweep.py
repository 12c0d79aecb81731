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
3 matplotlib missing (Debian's python3-matplotlib; use /usr/bin/python3),
4 an output file could not be written (a full disk).

Unusable input is refused with one line on stderr, naming the file (and the
line of points.jsonl) and what is wrong, before any picture is drawn:
  - points.jsonl, metrics.json, sweep.json and tune.json must be regular
    files (not a FIFO, a directory or a device, checked with os.stat before
    any read); points.jsonl of at most 256 MiB (MAX_POINTS_BYTES: some
    100,000 points of about 2.5 KB, which Python holds in some ten times
    their size), the others of at most 64 MiB (MAX_JSON_BYTES); UTF-8
    without NUL bytes; JSON nested less deeply than Python's recursion
    limit (about 1000 levels); numbers within ±1e30 (MAX_MAGNITUDE: no
    figure clusterlab writes comes near it; beyond, a float cannot hold a
    long integer, and matplotlib fails on axis limits and colour scales).
    sweep.json and tune.json may be absent.
  - a point is an object with a string "scene" and "method" and a "config"
    object whose values are numbers (finite) or strings, as clusterlab
    writes them; the points of one scene and method have the same knobs.
  - at most MAX_POINTS points, MAX_METHODS methods per scene,
    MAX_VARYING_KNOBS knobs varying per scene and method, MAX_HEATMAP_VALUES
    values of a knob in a heatmap, MAX_LINE_VALUES in a line plot and
    MAX_PICTURES pictures in all: beyond them the pictures would be
    unreadable and take unbounded time and memory.
A picture or plots.json that cannot be written (a FIFO, a directory or a
device in its place) is refused the same way, after the pictures before it.
Names go into file names slugged and, beyond 40 characters, cut and ended
with a hash of the whole name; into pictures cut to 60 characters, "$"
escaped. Anything else that goes wrong is still one line and exit 2.
"""

import argparse
import hashlib
import io
import json
import math
import os
import re
import stat
import sys
import textwrap

DEFAULT_METRIC = "cost_ratio_ao"  # the tune's objective, as base/metric_catalogue.hpp's kDefaultRankingMetric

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


class OutputError(InputError):
    """A picture or plots.json could not be written (a full disk): exit 4,
    which clusterlab treats as a failure of the whole sweep or tune, where
    unusable input (exit 2) only skips the pictures."""


# Limits on the input (the module docstring says why).
MAX_POINTS_BYTES = 256 << 20
MAX_JSON_BYTES = 64 << 20
MAX_MAGNITUDE = 1e30
MAX_POINTS = 200_000
MAX_METHODS = 50
MAX_VARYING_KNOBS = 10
MAX_HEATMAP_VALUES = 50
MAX_LINE_VALUES = 1000
MAX_PICTURES = 1000
# Characters of a name in a picture and in a message.
MAX_SHOWN = 60


def shown(text, limit=MAX_SHOWN):
    """`text` for a message or a picture: cut to `limit` characters and
    control characters escaped, so that a 10,000-character scene name or one
    holding a newline keeps the message one readable line."""
    text = str(text)
    cut = len(text) > limit
    text = "".join(c if c.isprintable() else repr(c)[1:-1] for c in text[:limit])
    return text[:limit - 1] + "…" if cut or len(text) > limit else text


def label(text):
    """`text` as matplotlib text: shown(), with "$" escaped, which would
    otherwise start mathtext (and a name like "$\\x" would fail to draw)."""
    return shown(text).replace("$", r"\$")


FILE_KINDS = ((stat.S_ISDIR, "a directory"), (stat.S_ISFIFO, "a FIFO"), (stat.S_ISCHR, "a character device"),
              (stat.S_ISBLK, "a block device"), (stat.S_ISSOCK, "a socket"))


def not_regular(mode):
    """What a file of st_mode `mode` is when it is not a regular file, else None."""
    if stat.S_ISREG(mode):
        return None
    return next((kind for test, kind in FILE_KINDS if test(mode)), "not a regular file")


def open_regular(path, limit, missing):
    """`path` opened for reading in binary, when it is a regular file of at
    most `limit` bytes; InputError `missing` when it does not exist. Checked
    before any read: a FIFO would block, /dev/zero never end."""
    try:
        kind = not_regular(os.stat(path).st_mode)
        if kind:
            raise InputError(f"{path}: {kind}, not a regular file")
        # O_NONBLOCK: should a FIFO replace the file after the stat, the open
        # does not wait for a writer, and the fstat below refuses it.
        fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK | os.O_CLOEXEC)
    except FileNotFoundError:
        raise InputError(missing) from None
    except OSError as error:
        raise InputError(f"{path}: cannot open ({error.strerror})") from None
    file = os.fdopen(fd, "rb")
    info = os.fstat(fd)
    problem = not_regular(info.st_mode)
    if problem:
        problem = f"{problem}, not a regular file"
    elif info.st_size > limit:
        problem = f"{info.st_size} bytes, more than the {limit} this script reads"
    if problem:
        file.close()
        raise InputError(f"{path}: {problem}")
    return file


def json_int(text):
    """An integer of JSON text, refused beyond MAX_MAGNITUDE. Its digits are
    counted first: Python converts at most 4300, and a float holds no
    integer of more than 309."""
    digits = len(text.lstrip("-"))
    if digits > 31 or abs(int(text)) > MAX_MAGNITUDE:
        raise InputError(f"an integer of {digits} digits, beyond the ±{MAX_MAGNITUDE:g} this script draws")
    return int(text)


def json_float(text):
    """A number with a fraction or an exponent of JSON text, refused beyond
    MAX_MAGNITUDE (1e999 would be infinite)."""
    value = float(text)
    if abs(value) > MAX_MAGNITUDE:
        raise InputError(f"the number {shown(text, 24)}, beyond the ±{MAX_MAGNITUDE:g} this script draws")
    return value


def parse_json(data):
    """The JSON of bytes `data`, or InputError saying what is wrong."""
    if b"\0" in data:
        raise InputError("a NUL byte: binary, not JSON text")
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as error:
        raise InputError(f"not UTF-8 (byte 0x{data[error.start]:02x} at offset {error.start})") from None
    try:
        return json.loads(text, parse_int=json_int, parse_float=json_float)
    except json.JSONDecodeError as error:
        raise InputError(f"not JSON ({error.msg})") from None
    except RecursionError:
        raise InputError("not JSON this script reads (nested too deeply)") from None


def read_json(path, missing):
    """The JSON of file `path` (see open_regular), or InputError."""
    with open_regular(path, MAX_JSON_BYTES, missing) as file:
        data = file.read(MAX_JSON_BYTES + 1)
    if len(data) > MAX_JSON_BYTES:  # it grew since the fstat
        raise InputError(f"{path}: more than the {MAX_JSON_BYTES} bytes this script reads")
    try:
        return parse_json(data)
    except InputError as error:
        raise InputError(f"{path}: {error}") from None


def value_problem(value):
    """Why `value` is not a knob value (a finite number or a string, what
    clusterlab writes), or None."""
    if isinstance(value, str) or (isinstance(value, (int, float)) and not isinstance(value, bool) and
                                  math.isfinite(value)):
        return None
    if isinstance(value, float):
        return f"is {value}, not a finite number"
    kinds = {bool: "a boolean", list: "a list", dict: "an object", type(None): "null"}
    return f"is {kinds.get(type(value), type(value).__name__)}, not a number or a string"


def config_problem(config):
    """Why `config` is not a config object, or None."""
    for key, value in config.items():
        problem = value_problem(value)
        if problem:
            return f"config.{shown(key)} {problem}"
    return None


def read_points(folder):
    path = os.path.join(folder, "points.jsonl")
    if not os.path.isdir(folder):
        raise InputError(f"{folder}: no such folder")
    points = []
    # The knobs of the first point of each scene and method, and its line:
    # a picture needs every point of it to have them.
    knobs = {}
    read = 0
    with open_regular(path, MAX_POINTS_BYTES, f"{folder}: no points.jsonl") as lines:
        for number, line in enumerate(lines, 1):
            read += len(line)
            if read > MAX_POINTS_BYTES:  # it grew since the fstat
                raise InputError(f"{path}: more than the {MAX_POINTS_BYTES} bytes this script reads")
            if not line.strip():
                continue
            try:
                point = parse_json(line)
            except InputError as error:
                raise InputError(f"{path}:{number}: {error}") from None
            if not isinstance(point, dict) or not isinstance(point.get("scene"), str) or not isinstance(
                    point.get("method"), str) or not isinstance(point.get("config"), dict):
                raise InputError(f"{path}:{number}: a point needs \"scene\", \"method\" and a \"config\" object")
            problem = config_problem(point["config"])
            if problem:
                raise InputError(f"{path}:{number}: {problem}")
            group = (point["scene"], point["method"])
            first, keys = knobs.setdefault(group, (number, set(point["config"])))
            if keys != set(point["config"]):
                missing = sorted(keys - set(point["config"]))
                extra = sorted(set(point["config"]) - keys)
                problem = f"no config.{shown(missing[0])}" if missing else f"config.{shown(extra[0])} too"
                raise InputError(f"{path}:{number}: {problem}, unlike line {first} of the same scene and method "
                                 f"({shown(point['scene'])}, {shown(point['method'])})")
            points.append(point)
            if len(points) > MAX_POINTS:
                raise InputError(f"{path}:{number}: more than {MAX_POINTS} points")
    if not points:
        raise InputError(f"{path}: no points")
    return points


def read_catalogue(path):
    """METRICS from clusterlab's metrics.json at `path`."""
    hint = f"`clusterlab metrics --json > {path}` writes one"
    missing = f"{path}: no metric catalogue ({hint})"
    try:
        catalogue = read_json(path, missing)
    except InputError as error:
        raise InputError(error if str(error) == missing else f"{error} ({hint})") from None
    entries = catalogue.get("metrics") if isinstance(catalogue, dict) else None
    if not isinstance(entries, list) or not all(isinstance(m, dict) and isinstance(m.get("name"), str)
                                                for m in entries):
        raise InputError(f"{path}: not a clusterlab metric catalogue ({hint})")
    for m in entries:
        for field in ("label", "unit", "better"):
            if not isinstance(m.get(field, ""), str):
                raise InputError(f"{path}: the {field} of metric {shown(m['name'])} is not a string")
    directions = {"lower": "min", "higher": "max"}
    return {m["name"]: (m.get("label", m["name"]), m.get("unit", ""), directions.get(m.get("better")))
            for m in entries}


def read_folder_json(folder, name):
    """FOLDER/sweep.json or FOLDER/tune.json as an object; None when absent."""
    path = os.path.join(folder, name)
    if not os.path.lexists(path):
        return None
    content = read_json(path, f"{path}: no such file")
    if not isinstance(content, dict):
        raise InputError(f"{path}: not a JSON object")
    return content


def folder_metric(settings):
    """The "metric" that sweep.json or tune.json names, if any; `settings`
    maps each name to its content (None when absent)."""
    for name in ("sweep.json", "tune.json"):
        metric = (settings[name] or {}).get("metric")
        if isinstance(metric, str):
            return metric
    return None


def folder_default(folder, tune):
    """The default config: tune.json's (`tune`, its content), else DEFAULT_CONFIG."""
    default = (tune or {}).get("default")
    config = default.get("config") if isinstance(default, dict) else None
    if not isinstance(config, dict):
        return DEFAULT_CONFIG
    problem = config_problem(config)
    if problem:
        raise InputError(f"{os.path.join(folder, 'tune.json')}: default.{problem}")
    return config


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


def determines(a, b):
    """Whether knob a's value fixes knob b's across the points, given each
    knob's values as a list in the points' order."""
    seen = {}
    for key, value in zip(a, b):
        if seen.setdefault(key, value) != value:
            return False
    return True


def varying_knobs(points):
    """The config keys with more than one value, in KNOB_ORDER; of two that
    move together (tune --tune-sizes keeps min_size a fixed fraction of
    max_size) only the later one, which would otherwise give heatmaps of a
    diagonal. InputError for more than MAX_VARYING_KNOBS, before the pairs
    are compared."""
    knobs = sorted({k for p in points for k in p["config"]}, key=knob_key)
    values = {k: [json.dumps(p["config"].get(k)) for p in points] for k in knobs}
    knobs = [k for k in knobs if len(set(values[k])) > 1]
    if len(knobs) > MAX_VARYING_KNOBS:
        raise InputError(f"{len(knobs)} knobs vary, more than the {MAX_VARYING_KNOBS} this script draws")
    return [k for i, k in enumerate(knobs)
            if not any(determines(values[k], values[j]) and determines(values[j], values[k]) for j in knobs[i + 1:])]


def best_point(points, metric, direction):
    best = None
    for point in points:
        value = metric_value(point, metric)
        if value is not None and (best is None or better(value, metric_value(best, metric), direction or "min")):
            best = point
    return best


def slug(text):
    """`text` as a part of a file name. Beyond 40 characters it is cut and
    ends with a hash of the whole text, which keeps two long names apart and
    a heatmap's name of five parts below the 255 bytes a file name may have."""
    name = re.sub(r"[^A-Za-z0-9_.-]+", "_", str(text)).strip("_") or "x"
    if len(name) > 40:
        digest = hashlib.sha1(str(text).encode("utf-8", "surrogatepass")).hexdigest()[:8]
        name = f"{name[:31]}-{digest}"
    return name


def catalogue_text(text):
    """A metric's label or unit from metrics.json as matplotlib text: longer
    than any clusterlab writes is cut, "$" escaped (see label)."""
    return shown(text, 200).replace("$", r"\$")


def title(scene, method, metric):
    name, unit, _ = describe(metric)
    return (f"{label(scene)}, {label(method)}: {catalogue_text(name)}\n{label(metric)}" +
            (f" in {catalogue_text(unit)}" if unit else ""))


def axis_label(metric, width=44):
    """The metric's label and unit, wrapped so that it fits beside a plot."""
    name, unit, _ = describe(metric)
    name, unit = catalogue_text(name), catalogue_text(unit)
    return textwrap.fill(f"{name} [{unit}]" if unit else name, width)


def format_value(value):
    return f"{value:.4g}"


def format_knob(value):
    """A knob value as the user typed it: points.jsonl holds float knobs as
    doubles (0.1f is 0.10000000149011612)."""
    return f"{value:.6g}" if isinstance(value, float) else label(value)


def format_config(config):
    return ", ".join(f"{label(k)} {format_knob(v)}" for k, v in sorted(config.items()))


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
    figure.colorbar(image, ax=axes, label=f"{label(metric)} [{catalogue_text(describe(metric)[1])}]")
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
    axes.set_xlabel(label(column_knob))
    axes.set_ylabel(label(row_knob))
    held = format_config(fixed)
    axes.set_title(title(scene, method, metric) + f"\nbest (red) {format_value(best['value'])} at {label(row_knob)} "
                   f"{format_knob(rows[best['row']])}, {label(column_knob)} {format_knob(columns[best['column']])}" +
                   (f"; {held}" if held else ""),
                   fontsize=9)
    name = f"heatmap-{slug(scene)}-{slug(method)}-{slug(row_knob)}-{slug(column_knob)}-{slug(metric)}.png"
    figure.tight_layout()
    save(figure, folder, name)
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
    axes.plot(positions, ys, "o-", color="tab:blue", label=label(method))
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
    axes.set_xlabel(label(knob))
    axes.set_ylabel(axis_label(metric))
    axes.set_title(title(scene, method, metric), fontsize=9)
    axes.legend(fontsize=7)
    axes.grid(alpha=0.3)
    name = f"line-{slug(scene)}-{slug(method)}-{slug(knob)}-{slug(metric)}.png"
    figure.tight_layout()
    save(figure, folder, name)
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
    for mark, i in marked.items():
        axes.scatter([pairs[i][0]], [pairs[i][1]], s=90, facecolors="none", edgecolors="black", zorder=4)
        text = "default = best" if mark == "default" and marked.get("best") == i else mark
        if mark == "best" and marked.get("default") == i:
            continue
        axes.annotate(text, (pairs[i][0], pairs[i][1]), xytext=(8, 8 if mark == "best" else -14),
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
    save(figure, folder, name)
    plt.close(figure)
    return {"kind": "pareto", "file": name, "scene": scene, "metric": metric, "points": len(chosen),
            "log_scale": logarithmic,
            "marked": {mark: {"config": chosen[i]["config"], "cluster_count": pairs[i][0], "value": pairs[i][1]}
                       for mark, i in marked.items()},
            "front": [{"method": chosen[i]["method"], "config": chosen[i]["config"], "cluster_count": pairs[i][0],
                       "value": pairs[i][1]} for i in front]}


def time_ratio(point, kind):
    """The two-level/flat time ratio of a point (the inverse of its throughput
    ratio `KIND_ratio`) as (median, min, max), from its repeats when it has
    them; None when it was not timed."""
    spread = point.get("spread", {}).get(f"{kind}_ratio") if isinstance(point.get("spread"), dict) else None
    samples = spread.get("samples") if isinstance(spread, dict) else None
    if isinstance(samples, list) and samples and all(isinstance(v, (int, float)) and not isinstance(v, bool) and
                                                     v > 0 and math.isfinite(1.0 / v) for v in samples):
        times = sorted(1.0 / v for v in samples)
        middle = len(times) // 2
        median = times[middle] if len(times) % 2 else 0.5 * (times[middle - 1] + times[middle])
        return median, times[0], times[-1]
    ratio = metric_value(point, f"{kind}_ratio")
    return (1.0 / ratio, 1.0 / ratio, 1.0 / ratio) if ratio and ratio > 0 and math.isfinite(1.0 / ratio) else None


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
                                  color=colours[method], label=label(method) if method not in used else None)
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
    figure.suptitle(f"{label(scene)}: deterministic counts against the measured time ratio "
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
    save(figure, folder, name)
    plt.close(figure)
    return {"kind": "scatter", "file": name, "scene": scene, "methods": methods, "panels": drawn}


def write_output(path, data):
    """Writes bytes `data` to `path`, refused when `path` is there and is not a
    regular file: a FIFO there would block the write, a symbolic link to
    /dev/zero swallow it. O_NONBLOCK: a FIFO without a reader fails the open."""
    try:
        fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_TRUNC | os.O_NONBLOCK | os.O_CLOEXEC, 0o666)
        with os.fdopen(fd, "wb") as file:
            kind = not_regular(os.fstat(fd).st_mode)
            if kind:
                raise InputError(f"{path}: {kind}, not a regular file")
            file.write(data)
    except OSError as error:
        raise OutputError(f"{path}: cannot write ({error.strerror})") from None


def save(figure, folder, name):
    picture = io.BytesIO()
    figure.savefig(picture, format="png", dpi=90)
    write_output(os.path.join(folder, name), picture.getvalue())


def grid_plan(points, metric, scene_points):
    """The heatmaps or the line plot of one scene and method, as (draw
    function, its arguments after plt, folder, scene and method); InputError
    when a knob has more values than MAX_HEATMAP_VALUES or MAX_LINE_VALUES,
    so that nothing is drawn of input refused."""
    knobs = varying_knobs(points)
    best = best_point(points, metric, describe(metric)[2])
    if best is None or not knobs:
        return []
    if len(knobs) == 1:
        fixed = {k: v for k, v in best["config"].items() if k != knobs[0]}
        check_values(points, knobs[0], MAX_LINE_VALUES, "a line plot")
        return [(draw_line, (points, knobs[0], metric, fixed, scene_points))]
    plan = []
    for a in range(len(knobs)):
        for b in range(a + 1, len(knobs)):
            held = [k for k in knobs if k not in (knobs[a], knobs[b])]
            fixed = {k: best["config"].get(k) for k in held}
            sliced = [p for p in points if all(p["config"].get(k) == v for k, v in fixed.items())]
            check_values(sliced, knobs[a], MAX_HEATMAP_VALUES, "a heatmap")
            check_values(sliced, knobs[b], MAX_HEATMAP_VALUES, "a heatmap")
            plan.append((draw_heatmap, (sliced, knobs[a], knobs[b], metric, fixed)))
    return plan


def check_values(points, knob, limit, picture):
    count = len({p["config"][knob] for p in points})
    if count > limit:
        raise InputError(f"{shown(knob)} has {count} values, more than the {limit} {picture} shows")


def plan_pictures(folder, points, metric):
    """Every picture to draw, as (scene, its points, [(method, grid_plan)]),
    in the order of scenes and methods; InputError beyond the limits."""
    path = os.path.join(folder, "points.jsonl")
    # Each scene's points and each scene and method's, in the file's order
    # (which orders the baselines, ties and the marked points).
    scenes, groups_of = {}, {}
    for p in points:
        scenes.setdefault(p["scene"], []).append(p)
        groups_of.setdefault((p["scene"], p["method"]), []).append(p)
    plan, count = [], 0
    for scene in sorted(scenes):
        mine = scenes[scene]
        methods = sorted({p["method"] for p in mine})
        if len(methods) > MAX_METHODS:
            raise InputError(f"{path}: scene {shown(scene)} has {len(methods)} methods, more than {MAX_METHODS}")
        groups = []
        for method in methods:
            try:
                groups.append((method, grid_plan(groups_of[(scene, method)], metric, mine)))
            except InputError as error:
                raise InputError(f"{path}: scene {shown(scene)}, method {shown(method)}: {error}") from None
        count += sum(len(g) for _, g in groups) + 2  # and at most a Pareto plot and a scatter
        if count > MAX_PICTURES:
            raise InputError(f"{path}: more than the {MAX_PICTURES} pictures this script draws")
        plan.append((scene, mine, groups))
    return plan


def run(arguments):
    """main() but for the exit on unusable input (InputError)."""
    folder = arguments.folder
    points = read_points(folder)
    METRICS.update(read_catalogue(arguments.metrics or os.path.join(folder, "metrics.json")))
    settings = {name: read_folder_json(folder, name) for name in ("sweep.json", "tune.json")}
    metric = arguments.metric or folder_metric(settings) or DEFAULT_METRIC
    if not any(metric_value(p, metric) is not None for p in points):
        raise InputError(f"no point of {folder} has the metric '{shown(metric)}'")
    default_config = folder_default(folder, settings["tune.json"])
    plan = plan_pictures(folder, points, metric)
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("plot_sweep: matplotlib is missing (Debian's python3-matplotlib, with /usr/bin/python3)",
              file=sys.stderr)
        return 3

    pictures = []
    for scene, mine, groups in plan:
        for method, grid in groups:
            for draw, draw_arguments in grid:
                pictures.append(draw(plt, folder, scene, method, *draw_arguments))
        pictures.append(draw_pareto(plt, folder, scene, mine, metric, default_config))
        pictures.append(draw_scatter(plt, folder, scene, mine))
    pictures = [p for p in pictures if p is not None]
    name, unit, direction = describe(metric)
    text = json.dumps({"metric": metric, "label": name, "unit": unit, "better": direction, "plots": pictures},
                      indent=1)
    write_output(os.path.join(folder, "plots.json"), (text + "\n").encode("utf-8"))
    if not arguments.quiet:
        print(f"plot_sweep: {len(pictures)} pictures of {shown(metric)} in {folder}")
    return 0


def main():
    parser = argparse.ArgumentParser(description="Pictures of a clusterlab sweep or tune folder (points.jsonl).")
    parser.add_argument("folder", help="a folder holding points.jsonl; the pictures and plots.json go there")
    parser.add_argument("--quiet", action="store_true", help="no line on success")
    parser.add_argument("--metric", help=f"a metric of points.jsonl (default: sweep.json's or tune.json's "
                                         f"\"metric\", else {DEFAULT_METRIC}); `clusterlab metrics` lists them")
    parser.add_argument("--metrics", help="the metric catalogue (default: FOLDER/metrics.json, which clusterlab "
                                          "writes; `clusterlab metrics --json` prints it)")
    arguments = parser.parse_args()
    code = 2
    try:
        return run(arguments)
    except OutputError as error:
        message, code = str(error), 4
    except InputError as error:
        message = str(error)
    except Exception as error:  # pylint: disable=broad-except
        # Not a substitute for the checks above: a case none of them foresaw
        # still gets one line and the exit code of unusable input, not a
        # traceback.
        message = f"{arguments.folder}: unexpected {type(error).__name__}: {error}"
    # One line whatever the names in it hold.
    print("plot_sweep: " + message.replace("\n", "\\n").replace("\r", "\\r"), file=sys.stderr)
    return code


if __name__ == "__main__":
    sys.exit(main())
