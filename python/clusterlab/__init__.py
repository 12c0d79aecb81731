"""clusterlab from Python: clusterlib's clusters of numpy arrays, and a
clusterlab command's results as pandas DataFrames.

    import numpy, clusterlab
    positions, triangles, name = clusterlab.load_scene("terrain", triangles=100_000)
    clusters = clusterlab.cluster(positions, triangles, min_size=32, max_size=128)
    sizes = clusters.ranges[:, 1]          # triangles per cluster
    first = clusters.items[clusters.ranges[0, 0]:][:sizes[0]]

    points = clusterlab.read("results/sweep-terrain")   # one row per point

doc/python.md has the set-up and a longer example. The clusters are the
ones `clusterlab run --export-clusters` writes for the same mesh and knobs,
byte for byte (the same code makes both).
"""

from collections import namedtuple

from . import _native
from .results import read, read_clusters, read_clu, clu_bytes

__all__ = ["Clusters", "ClusterError", "cluster", "cluster_boxes", "load_scene", "read", "read_clusters",
           "read_clu", "clu_bytes", "clusterlib_version"]

ClusterError = _native.ClusterError
ClusterError.__doc__ = """clusterlib refused the input or the knobs. `code` is the result's
name, e.g. "NVCLUSTER_ERROR_INVALID_CONFIG_CLUSTER_SIZES" or
"NVCLUSTER_ERROR_NON_FINITE_INPUT" (clusterlib/include/nvcluster/nvcluster.h)."""

Clusters = namedtuple("Clusters", ["ranges", "items"])
Clusters.__doc__ = """A clustering: cluster c is items[ranges[c, 0] : ranges[c, 0] + ranges[c, 1]].

ranges  uint32 array of shape (clusters, 2): offset into items, count.
items   uint32 array of shape (items,): a permutation of the input's indices."""


def cluster(positions, triangles, *, min_size=32, max_size=128, cost_underfill=0.1, cost_overlap=0.1,
            max_vertices=None, cost_underfill_vertices=0.0, adjacency=None, presplit=0, threads=0):
    """Clusters a triangle mesh with clusterlib, as `clusterlab run` does.

    positions  float32 array of shape (vertices, 3), C-contiguous; read in
               place. Other float dtypes raise TypeError rather than being
               rounded silently: convert with .astype(numpy.float32).
    triangles  integer array of shape (triangles, 3), vertex indices; a
               C-contiguous uint32 array is read in place, other integer
               dtypes are converted. An index outside positions raises
               ValueError naming the triangle.
    min_size, max_size        triangles per cluster ([min, max] is
                              guaranteed but for one cluster of a mesh whose
                              count cannot be cut so).
    cost_underfill, cost_overlap, cost_underfill_vertices
                              clusterlib's costs (doc/algorithm.md).
    max_vertices              unique vertices per cluster, None for no limit
                              (an active limit makes min_size ignored).
    adjacency                 None (or "none"), "edges" or "vertices": the
                              neighbours clusterlib is told about, which add
                              its ratio-cut cost.
    presplit                  clusterlib's preSplitThreshold, 0 for off.
    threads                   0: every thread TBB has; 1: the calling
                              thread only; n: an arena of n threads. The
                              clusters are the same whatever the count.

    Returns Clusters(ranges, items). The GIL is released while clusterlib
    runs. Raises ClusterError (with its `code`) for anything clusterlib
    refuses: min_size > max_size, non-finite positions, and so on.
    """
    return Clusters(*_native.cluster_triangles(
        positions, triangles, min_size, max_size, cost_underfill, cost_overlap, presplit,
        0 if max_vertices is None else max_vertices, cost_underfill_vertices,
        "none" if adjacency is None else adjacency, threads))


def cluster_boxes(boxes, centroids, *, min_size=32, max_size=128, cost_underfill=0.1, cost_overlap=0.1,
                  presplit=0, threads=0):
    """Clusters items that are not triangles: one box and one point each.

    boxes      float32 array of shape (n, 2, 3) (min corner, max corner) or
               (n, 6) (min x, y, z, max x, y, z), C-contiguous; read in place.
    centroids  float32 array of shape (n, 3): the point each item is sorted
               by (usually its box's centre).

    The knobs and the result are those of cluster(). An inverted or
    non-finite box raises ClusterError.
    """
    return Clusters(*_native.cluster_boxes(boxes, centroids, min_size, max_size, cost_underfill, cost_overlap,
                                           presplit, threads))


def load_scene(scene, triangles=1_000_000):
    """A scene as `clusterlab run --scene` loads it: a built-in name
    ("terrain", "city", "foliage", "spheres", of about `triangles`
    triangles) or a glTF file (.glb or .gltf, every mesh instance in world
    space).

    Returns (positions, triangles, name): float32 (vertices, 3), uint32
    (triangles, 3) and the scene's name. Raises ValueError with the
    loader's reason for a file it cannot read.
    """
    return _native.load_scene(scene, triangles)


def clusterlib_version():
    """NVCLUSTER_VERSION of the linked clusterlib (2)."""
    return _native.clusterlib_version()
