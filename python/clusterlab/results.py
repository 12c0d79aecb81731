"""The clusterlab command's result folders and .clu files, read back.

The command writes every table these read (doc/results-schema.md); this
module only finds the right file and hands it to pandas, so a DataFrame's
columns are the file's, in its order.
"""

import json
import os
import struct

import numpy


def _pandas():
    try:
        import pandas
    except ImportError as e:  # the clustering half works without pandas
        raise ImportError("clusterlab.read needs pandas (Debian: python3-pandas)") from e
    return pandas


def _kind(folder):
    """"run", "sweep" or "tune": which command wrote `folder`."""
    for name, kind in (("sweep.json", "sweep"), ("tune.json", "tune"), ("run.json", "run")):
        if os.path.isfile(os.path.join(folder, name)):
            return kind
    raise ValueError(f"{folder}: not a clusterlab results folder (no run.json, sweep.json or tune.json)")


def read(folder):
    """One row per point of a results folder, as a pandas DataFrame.

    A run's folder gives its run.csv (one row per method), a sweep's and a
    tune's their points.csv (one row per scene, method and config): the
    same columns in each, nested keys joined with "." (config.cost_overlap,
    build.top_seconds) and lists with ";". A sweep that is not complete
    (sweep.json's status not "complete") raises ValueError rather than giving
    part of its points as if they were all.
    """
    folder = os.fspath(folder)
    kind = _kind(folder)
    if kind == "sweep":
        with open(os.path.join(folder, "sweep.json"), encoding="utf-8") as f:
            if json.load(f).get("status") != "complete":
                raise ValueError(f"{folder}: the sweep is not complete (run it again with --resume)")
    table = os.path.join(folder, "run.csv" if kind == "run" else "points.csv")
    if not os.path.isfile(table):
        raise ValueError(f"{folder}: {os.path.basename(table)} is missing (written by an older clusterlab?)")
    return _pandas().read_csv(table)


def read_clusters(run_folder, method):
    """The per-cluster table of one method of a run (METHOD_clusters.csv), as
    a pandas DataFrame: cluster, triangles, vertices, min_x ... max_z,
    surface_area, primary_pierced, ao_pierced, primary_visits, ao_visits.
    Row c is cluster c of the run's clustering (and of its .clu export).
    """
    run_folder = os.fspath(run_folder)
    path = os.path.join(run_folder, f"{method}_clusters.csv")
    if not os.path.isfile(path):
        have = sorted(n[:-len("_clusters.csv")] for n in os.listdir(run_folder) if n.endswith("_clusters.csv"))
        raise ValueError(f"{run_folder}: no table of method '{method}' (the run has: {', '.join(have) or 'none'})")
    return _pandas().read_csv(path)


def clu_bytes(clusters):
    """The .clu file of a clustering (doc/clu-format.md), as bytes: what
    `clusterlab run --export-clusters` writes and `--clusters` reads."""
    ranges = numpy.ascontiguousarray(clusters.ranges, dtype="<u4")
    items = numpy.ascontiguousarray(clusters.items, dtype="<u4")
    return b"CLU1" + struct.pack("<II", ranges.shape[0], items.shape[0]) + ranges.tobytes() + items.tobytes()


def read_clu(path):
    """A .clu file as Clusters(ranges, items). Raises ValueError when its
    size does not match its header. The command checks more (every item
    once) when it reads one."""
    from . import Clusters
    with open(path, "rb") as f:
        data = f.read()
    if len(data) < 12 or data[:4] != b"CLU1":
        raise ValueError(f"{path}: not a .clu file (no CLU1 header)")
    clusters, items = struct.unpack_from("<II", data, 4)
    if len(data) != 12 + 8 * clusters + 4 * items:
        raise ValueError(f"{path}: {len(data)} bytes, but its header says {clusters} clusters and {items} items")
    ranges = numpy.frombuffer(data, dtype="<u4", count=2 * clusters, offset=12).reshape(clusters, 2)
    order = numpy.frombuffer(data, dtype="<u4", count=items, offset=12 + 8 * clusters)
    return Clusters(ranges.astype(numpy.uint32), order.astype(numpy.uint32))
