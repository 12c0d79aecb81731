"""The clusterlab command's result folders and .clu files, read back.

The command writes every table these read (doc/results-schema.md); this
module only finds the right file and hands it to pandas, so a DataFrame's
columns are the file's, in its order.
"""

import json
import os
import stat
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


def _clu_array(values, name, columns):
    """`values` as little-endian uint32 in a C-contiguous array of `columns`
    columns (0: one dimension), or ValueError/TypeError naming `name`."""
    array = numpy.asarray(values)
    if array.dtype.kind not in "ui":
        raise TypeError(f"clu_bytes: {name} must be an integer array, not {array.dtype}")
    if columns and (array.ndim != 2 or array.shape[1] != columns):
        raise ValueError(f"clu_bytes: {name} must have shape (n, {columns}), not {array.shape}")
    if not columns and array.ndim != 1:
        raise ValueError(f"clu_bytes: {name} must be one-dimensional, not of shape {array.shape}")
    if array.size and (array.min() < 0 or int(array.max()) > 0xFFFFFFFF):
        raise ValueError(f"clu_bytes: {name} must lie in 0 to 2^32 - 1")
    if len(array) > 0xFFFFFFFF:
        raise ValueError(f"clu_bytes: {len(array)} {name} do not fit the header's 32-bit count")
    return numpy.ascontiguousarray(array, dtype="<u4")


def clu_bytes(clusters):
    """The .clu file of a clustering (doc/clu-format.md), as bytes: what
    `clusterlab run --export-clusters` writes and `--clusters` reads.
    Raises TypeError for ranges or items that are not integers and
    ValueError for ranges not of shape (n, 2) or values beyond 32 bits."""
    ranges = _clu_array(clusters.ranges, "ranges", 2)
    items = _clu_array(clusters.items, "items", 0)
    return b"CLU1" + struct.pack("<II", ranges.shape[0], items.shape[0]) + ranges.tobytes() + items.tobytes()


def read_clu(path):
    """A .clu file as Clusters(ranges, items). Raises OSError for a path
    that is not a regular file (a FIFO, a device: never read, so never a
    hang) and ValueError when its size does not match its header, which is
    checked before the body is read. The command checks more (every item
    once) when it reads one."""
    from . import Clusters
    path = os.fspath(path)
    info = os.stat(path)
    if not stat.S_ISREG(info.st_mode):
        raise OSError(f"{path}: not a regular file (a .clu file is read only from one)")
    with open(path, "rb") as f:
        header = f.read(12)
        if len(header) < 12 or header[:4] != b"CLU1":
            raise ValueError(f"{path}: not a .clu file (no CLU1 header)")
        clusters, items = struct.unpack_from("<II", header, 4)
        size = os.fstat(f.fileno()).st_size
        if size != 12 + 8 * clusters + 4 * items:
            raise ValueError(f"{path}: {size} bytes, but its header says {clusters} clusters and {items} items")
        data = f.read()
    if len(data) != 8 * clusters + 4 * items:  # the file changed while read
        raise ValueError(f"{path}: changed while read")
    ranges = numpy.frombuffer(data, dtype="<u4", count=2 * clusters).reshape(clusters, 2)
    order = numpy.frombuffer(data, dtype="<u4", count=items, offset=8 * clusters)
    return Clusters(ranges.astype(numpy.uint32), order.astype(numpy.uint32))
